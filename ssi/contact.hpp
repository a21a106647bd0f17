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
// Newton starts at the fractions (fu, fv) of the leaf's rectangles.
std::optional<State> parallel_normals_point(const SurfacePair& surfaces, const geom::BezierPatch& pa,
                                            const geom::BezierPatch& pb, double fu = 0.5, double fv = 0.5);

// What kind of contact the surfaces make at x (on both surfaces with parallel normals):
// the relative second fundamental form is definite (a tangent point), indefinite (two branches
// cross) or degenerate (a tangent curve, or coincidence).
SsiNode::Kind classify_contact(const SurfacePair& surfaces, const State& x);

// The difference of the second fundamental forms, II_A - II_B, in an orthonormal basis
// (e1, e2) of the common tangent plane at a contact x; scale: the larger form's norm.
struct RelativeCurvature {
  Vec3 e1, e2;
  Eigen::Matrix2d d;
  double scale = 1.0;
};
RelativeCurvature relative_curvature(const SurfacePair& surfaces, const State& x);
// The direction in which the relative curvature vanishes: along a tangent curve, its tangent.
Vec3 tangent_curve_direction(const RelativeCurvature& rc);

// A's tangents dotted with B's normal at A(uv)'s foot point on B (searched from foot_start):
// zero where the normals are parallel. Returns the residual and the foot point.
std::optional<std::pair<Vec2, Vec2>> parallel_residual(const SurfacePair& surfaces, const Vec2& uv,
                                                       const Vec2& foot_start);

}  // namespace brep::ssi
