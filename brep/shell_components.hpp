#pragma once
// The shells of a solid: its patches grouped by the edges they share.

#include <vector>

#include "brep/solid.hpp"

namespace brep {

// Each shell as its patch indices in increasing order, the shells ordered by their first patch.
std::vector<std::vector<int>> shell_components(const Solid& s);

}  // namespace brep
