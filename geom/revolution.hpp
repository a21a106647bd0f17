#pragma once
// Surfaces of revolution, exact (The NURBS Book, A8.1), and the sphere built from one.

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// The profile turned about the axis (origin, unit direction) by `angle` in (0, 2 pi] (or up to
// kMaxArcTurns turns, the surface then covering itself),
// counter-clockwise seen from the axis' tip. u runs along the circles over [0, angle], v
// along the profile; Su x Sv points away from the axis where the profile climbs along the
// axis direction. Profile points on the axis give degenerate (pole) edges.
NurbsSurface revolve(const NurbsCurve3& profile, const Vec3& axis_origin, const Vec3& axis_direction, double angle);

// The sphere: u the longitude over [0, 2 pi] from x_axis towards axis x x_axis, v from the
// south pole to the north pole of `axis`; normals point outwards.
NurbsSurface sphere_surface(const Vec3& center, double radius, const Vec3& axis = Vec3::UnitZ(),
                            const Vec3& x_axis = Vec3::UnitX());

}  // namespace brep::geom
