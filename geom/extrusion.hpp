#pragma once
// Surfaces of linear extrusion, exact: S(u, v) = C(u) + v d over v in [0, 1], with as many
// spans and as high a degree across as asked (the shape is the same; a finer net across is for
// those who will deform it, as the smooth connection does its base faces).

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// Throws brep::Error for a degree below 1, fewer than 1 span, or a zero direction.
NurbsSurface extrusion(const NurbsCurve3& profile, const Vec3& direction, int degree_v = 1, int spans_v = 1);

}  // namespace brep::geom
