#pragma once
// Exact NURBS forms of the analytic surfaces the SSI tests intersect, and the checks every SSI
// result must pass whatever the case.

#include "geom/nurbs_surface.hpp"
#include "ssi/ssi.hpp"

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

// Asserts (gtest) what every result must satisfy: each point within the point tolerance of
// both surfaces at its parameters, and the measured deviations within the fit tolerance and
// true on dense samples.
void expect_valid(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const ssi::SsiResult& r,
                  const ssi::SsiOptions& options = {});

}  // namespace brep::test
