#include "geom/nurbs_surface.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/revolution.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

TEST(NurbsSurface, RationalSphereLiesOnTheSphereWithOutwardNormals) {
  const Vec3 c(0.5, -1.0, 2.0);
  const double r = 2.5;
  const Vec3 axis = Vec3(1, 2, 2).normalized();
  const Vec3 x = axis.unitOrthogonal();
  const NurbsSurface s = sphere_surface(c, r, axis, x);
  EXPECT_TRUE(s.is_rational());
  for (int i = 0; i <= 200; ++i) {
    const double u = s.first_u() + (s.last_u() - s.first_u()) * i / 200.0;
    for (int j = 0; j <= 200; ++j) {
      const double v = s.first_v() + (s.last_v() - s.first_v()) * j / 200.0;
      const Vec3 p = s.evaluate(u, v);
      EXPECT_NEAR(((p - c).norm() - r) / r, 0.0, 1e-14);
      const Vec3 n = s.normal(u, v);
      EXPECT_NEAR(n.dot((p - c) / r), 1.0, 1e-9) << "u " << u << " v " << v;
    }
  }
  // Poles lie on the axis.
  EXPECT_NEAR((s.evaluate(1.0, s.first_v()) - (c - r * axis)).norm(), 0.0, 1e-14 * r);
  EXPECT_NEAR((s.evaluate(2.0, s.last_v()) - (c + r * axis)).norm(), 0.0, 1e-14 * r);
}

TEST(NurbsSurface, SecondDerivativesMatchFiniteDifferences) {
  test::Rng rng(5);
  const NurbsSurface s = test::random_surface(rng, 3, 2, 7, 6, true);
  for (int i = 1; i < 20; ++i) {
    for (int j = 1; j < 20; ++j) {
      const double u = i / 20.0 + 0.0123;
      const double v = j / 20.0 - 0.0071;
      bool near_knot = false;
      for (double k : s.knots_u()) near_knot |= std::abs(k - u) < 1e-4;
      for (double k : s.knots_v()) near_knot |= std::abs(k - v) < 1e-4;
      if (near_knot) continue;
      const double h = 1e-5;
      const SurfaceD2 d = s.evaluate_d2(u, v);
      const SurfaceD1 up = s.evaluate_d1(u + h, v), um = s.evaluate_d1(u - h, v);
      const SurfaceD1 vp = s.evaluate_d1(u, v + h), vm = s.evaluate_d1(u, v - h);
      const double scale = 1 + d.duu.norm() + d.dvv.norm() + d.duv.norm();
      EXPECT_NEAR((d.duu - (up.du - um.du) / (2 * h)).norm(), 0.0, 1e-4 * scale);
      EXPECT_NEAR((d.dvv - (vp.dv - vm.dv) / (2 * h)).norm(), 0.0, 1e-4 * scale);
      EXPECT_NEAR((d.duv - (vp.du - vm.du) / (2 * h)).norm(), 0.0, 1e-4 * scale);
      EXPECT_NEAR((d.duv - (up.dv - um.dv) / (2 * h)).norm(), 0.0, 1e-4 * scale);
      Vec3 all[4][4];
      s.derivatives(u, v, 2, all);
      EXPECT_NEAR((all[1][1] - d.duv).norm(), 0.0, 1e-12 * scale);
      EXPECT_NEAR((all[0][0] - s.evaluate(u, v)).norm(), 0.0, 1e-14);
    }
  }
}

TEST(NurbsSurface, RejectsBadInput) {
  const std::vector<double> k{0, 0, 1, 1};
  const std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  EXPECT_NO_THROW(NurbsSurface(1, 1, k, k, 2, 2, pts));
  try {
    NurbsSurface(1, 1, k, k, 2, 3, pts);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidControlPoints);
    EXPECT_NE(std::string(e.what()).find("4 control points for a 2 x 3 net"), std::string::npos) << e.what();
  }
  try {
    NurbsSurface(1, 1, k, {0, 0, 0.5, 1}, 2, 2, pts);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidKnots);
    EXPECT_NE(std::string(e.what()).find("v direction"), std::string::npos) << e.what();
  }
  try {
    NurbsSurface(1, 1, k, k, 2, 2, pts, {1, 1, 0, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidWeights);
    EXPECT_NE(std::string(e.what()).find("control point (1, 0)"), std::string::npos) << e.what();
  }
  const NurbsSurface flat(1, 1, k, k, 2, 2, pts);
  Vec3 out[4][4];
  EXPECT_THROW(flat.derivatives(0.5, 0.5, 4, out), Error);
}

}  // namespace
}  // namespace brep::geom
