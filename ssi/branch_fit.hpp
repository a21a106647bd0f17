#pragma once
// The fitted curves of a branch: a cubic 3D curve and a cubic pcurve on each surface through
// the marched points at one shared parameter (the 3D chord length), with the deviations
// measured between the points (and refined where they exceed the fitting tolerance by
// inserting corrected points at the worst places).

#include <functional>
#include <optional>

#include "ssi/surface_pair.hpp"

namespace brep::ssi {

// How a point of the branch is solved from a guess and a constraint: the transversal
// corrector, or the tangent-curve one.
using BranchCorrector = std::function<std::optional<State>(const State& x0, const Constraint& c)>;

// Fills branch.curve, pcurves and deviations; may add points to branch.points.
void fit_branch(const SurfacePair& surfaces, SsiBranch& branch, const BranchCorrector& correct);

}  // namespace brep::ssi
