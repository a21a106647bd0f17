#pragma once
// Contact leaves: pairs of tiny pieces whose normals nearly agree. The place where the normals
// are exactly parallel (A's point, its foot point on B, and parallel normals there) is either
// on both surfaces, a contact (tangent point, crossing of two branches, or part of a tangent
// curve, told apart by the relative curvature), or at a distance, the deepest point of a loop
// that may be arbitrarily small and is then found through the iso-lines that pass over it.

#include <optional>

#include "geom/bezier_patch.hpp"
#include "ssi/surface_pair.hpp"

namespace brep::ssi {

// The state in the (slightly grown) leaf where A's normal is parallel to B's at A's foot point
// on B; nullopt when Newton does not converge there.
std::optional<State> parallel_normals_point(const SurfacePair& surfaces, const geom::BezierPatch& pa,
                                            const geom::BezierPatch& pb);

// What kind of contact the surfaces make at x (on both surfaces with parallel normals):
// the relative second fundamental form is definite (a tangent point), indefinite (two branches
// cross) or degenerate (a tangent curve, or coincidence).
SsiNode::Kind classify_contact(const SurfacePair& surfaces, const State& x);

}  // namespace brep::ssi
