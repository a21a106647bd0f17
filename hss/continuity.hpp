#pragma once
// How smoothly the levels of a hierarchical spline surface meet: the jumps of the derivatives
// across the edges their trimmed faces share. The faces of a hierarchy share their parameters,
// so both surfaces are evaluated at the same (u, v) on the edge.

#include "hss/trimmed_levels.hpp"

namespace brep::hss {

// The largest |d^order S_a / du^i dv^(order - i) - the same of S_b| over every mixture i, every
// shared edge and `samples` + 1 points along each; order in [0, 3]. Zero up to rounding for
// order < degree: the levels meet C^(degree - 1).
double largest_derivative_jump(const TrimmedLevels& levels, int order, int samples = 10);

}  // namespace brep::hss
