#pragma once
// Exact 3D images of curves in a surface's parameter domain, where an exact NURBS form of the
// same degree exists: isoparametric lines of any surface, and any curve on an affine surface
// (a planar parallelogram patch of degree 1 x 1). Trim edges of primitives are all of these.

#include <optional>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// The isoparametric curve of the surface where the parameter of direction `fixed` equals t:
// for fixed = kU, the curve v -> S(t, v).
NurbsCurve3 isoparametric_curve(const NurbsSurface& s, Direction fixed, double t);

// S(c(t)) as a NURBS curve on c's parameter domain when it is exact (c an iso-line: degree 1
// with constant u or v; or s affine); nullopt otherwise.
std::optional<NurbsCurve3> exact_image(const NurbsSurface& s, const NurbsCurve2& c);

// The curve in S's parameters whose image is c, for an affine S (nullopt otherwise): each
// homogeneous control point's foot in the plane, weights and knots kept. Exact when c lies in
// the plane (the image of the result is then c at every parameter, not only as a point set).
std::optional<NurbsCurve2> affine_preimage(const NurbsSurface& s, const NurbsCurve3& c);
// The same for the plane q(u, v) = origin + a (u - uv0.x) + b (v - uv0.y); nullopt where a
// and b are parallel.
std::optional<NurbsCurve2> affine_preimage(const Vec3& origin, const Vec3& a, const Vec3& b, const Vec2& uv0,
                                           const NurbsCurve3& c);

// Whether S is affine: degree 1 x 1, polynomial, with a parallelogram net.
bool is_affine(const NurbsSurface& s, double tolerance);

}  // namespace brep::geom
