#pragma once
// Tangent curves: where the surfaces touch along a curve (a sphere in a cylinder of its radius,
// a plane on a cylinder) the transversal marcher's system is singular. Such a curve is the set
// of A's points whose normal is parallel to B's at their foot point on B, at zero distance: it
// is traced on A by Gauss-Newton on those two conditions plus the plane of the step, from a
// contact point found in a contact leaf, in both directions, while the surfaces stay within
// the tolerance.

#include <vector>

#include "ssi/march.hpp"
#include "ssi/surface_pair.hpp"

namespace brep::ssi {

// The tangent curve through the contact x (empty when it does not continue from there).
Trace trace_tangent_curve(const SurfacePair& surfaces, const State& x);

// The point of the tangent curve near x0 on the constraint (the tangent-curve counterpart of
// SurfacePair::correct); nullopt when the surfaces do not touch there.
std::optional<State> correct_on_tangent_curve(const SurfacePair& surfaces, const State& x0, const Constraint& c);

}  // namespace brep::ssi
