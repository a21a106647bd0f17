#pragma once
// Exact NURBS forms of analytic surfaces for tests and benchmarks (planes, cylinders, cones,
// tori; spheres are geom::sphere_surface).

#include "geom/nurbs_surface.hpp"

namespace brep::test {

using geom::Vec3;

// The rectangle origin + s du + t dv, s, t in [0, 1] (a bilinear patch).
geom::NurbsSurface plane_surface(const Vec3& origin, const Vec3& du, const Vec3& dv);
// The cylinder of radius r about the axis through `origin` along unit `axis`, heights [z0, z1].
geom::NurbsSurface cylinder_surface(const Vec3& origin, const Vec3& axis, double r, double z0, double z1);
// The cone with apex at `apex` along unit `axis`, half-angle `angle`, heights [z0, z1] > 0.
geom::NurbsSurface cone_surface(const Vec3& apex, const Vec3& axis, double angle, double z0, double z1);
// The torus about the z axis through `center`.
geom::NurbsSurface torus_surface(const Vec3& center, double major, double minor);
// The sphere about a unit axis in any direction (its seam's side chosen from the axis).
geom::NurbsSurface tilted_sphere(const Vec3& center, double r, const Vec3& axis);

}  // namespace brep::test
