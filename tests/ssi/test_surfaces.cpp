#include "tests/ssi/test_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geom/circle.hpp"
#include "geom/revolution.hpp"
#include "ssi/branch_fit.hpp"

namespace brep::test {

geom::NurbsSurface plane_surface(const Vec3& origin, const Vec3& du, const Vec3& dv) {
  return geom::NurbsSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                            {origin, Vec3(origin + dv), Vec3(origin + du), Vec3(origin + du + dv)});
}

namespace {

Vec3 any_perpendicular(const Vec3& axis) {
  const Vec3 t = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return axis.cross(t).normalized();
}

}  // namespace

geom::NurbsSurface cylinder_surface(const Vec3& origin, const Vec3& axis, double r, double z0, double z1) {
  const Vec3 x = any_perpendicular(axis);
  const geom::NurbsCurve3 line(1, {0, 0, 1, 1}, {Vec3(origin + r * x + z0 * axis), Vec3(origin + r * x + z1 * axis)});
  return geom::revolve(line, origin, axis, 2.0 * std::numbers::pi);
}

geom::NurbsSurface cone_surface(const Vec3& apex, const Vec3& axis, double angle, double z0, double z1) {
  const Vec3 x = any_perpendicular(axis);
  const double t = std::tan(angle);
  const geom::NurbsCurve3 line(1, {0, 0, 1, 1},
                               {Vec3(apex + z0 * t * x + z0 * axis), Vec3(apex + z1 * t * x + z1 * axis)});
  return geom::revolve(line, apex, axis, 2.0 * std::numbers::pi);
}

geom::NurbsSurface torus_surface(const Vec3& center, double major, double minor) {
  const geom::NurbsCurve3 tube =
      geom::circle<3>(Vec3(center + major * Vec3::UnitX()), Vec3::UnitX(), Vec3::UnitZ(), minor);
  return geom::revolve(tube, center, Vec3::UnitZ(), 2.0 * std::numbers::pi);
}

void expect_valid(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const ssi::SsiResult& r,
                  const ssi::SsiOptions& options) {
  const double size = r.model_size;
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    const ssi::SsiBranch& br = r.branches[i];
    ASSERT_GE(br.points.size(), 2u) << "branch " << i;
    double worst = 0.0;
    for (const ssi::SsiPoint& p : br.points) {
      worst = std::max({worst, (a.evaluate(p.uv_a[0], p.uv_a[1]) - p.point).norm(),
                        (b.evaluate(p.uv_b[0], p.uv_b[1]) - p.point).norm()});
    }
    EXPECT_LE(worst, options.point_tolerance * size) << "branch " << i;
    EXPECT_TRUE(br.fit_converged) << "branch " << i;
    EXPECT_LE(br.curve_deviation, options.fit_tolerance * size) << "branch " << i;
    EXPECT_LE(std::max(br.pcurve_a_deviation, br.pcurve_b_deviation), options.fit_tolerance * size) << "branch " << i;
    // Re-measured densely, independently of the fitter's own sample places.
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    double dense = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = t0 + (t1 - t0) * k / 1000.0;
      const Vec3 c = br.curve.evaluate(t);
      const geom::Vec2 ua = br.pcurve_a.evaluate(t), ub = br.pcurve_b.evaluate(t);
      dense = std::max({dense, (a.evaluate(ua[0], ua[1]) - c).norm(), (b.evaluate(ub[0], ub[1]) - c).norm()});
    }
    EXPECT_LE(dense, 2.0 * options.fit_tolerance * size) << "branch " << i;
  }
}

}  // namespace brep::test
