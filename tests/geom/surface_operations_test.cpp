// Representation changes of surfaces, checked by dense sampling against the original.
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/clamping.hpp"
#include "geom/curve_on_surface.hpp"
#include "geom/extrusion.hpp"
#include "geom/degree_elevation.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"
#include "tests/support/random_nurbs.hpp"
#include "tests/support/shape_compare.hpp"

namespace brep::geom {
namespace {

constexpr double kShape = 1e-13;

class SurfaceOperations : public ::testing::TestWithParam<std::pair<int, int>> {
 protected:
  NurbsSurface surface(int salt = 0) {
    const auto [pu, pv] = GetParam();
    test::Rng rng(static_cast<unsigned>(1000 * pu + 10 * pv + salt));
    return test::random_surface(rng, pu, pv, pu + 4, pv + 5, true);
  }
};

TEST_P(SurfaceOperations, KnotInsertionInBothDirections) {
  const NurbsSurface s = surface();
  const NurbsSurface a = insert_knot(s, Direction::kU, 0.37, 1);
  EXPECT_EQ(a.count_u(), s.count_u() + 1);
  EXPECT_EQ(a.count_v(), s.count_v());
  EXPECT_LE(test::max_surface_difference(s, a), kShape * test::net_size(s));
  // A repeated value where the degree leaves room for it.
  const std::vector<double> extra{0.1, 0.55, s.degree_v() > 1 ? 0.55 : 0.56};
  const NurbsSurface b = refine_knots(s, Direction::kV, extra);
  EXPECT_EQ(b.count_v(), s.count_v() + 3);
  EXPECT_LE(test::max_surface_difference(s, b), kShape * test::net_size(s));
}

TEST_P(SurfaceOperations, SplittingKeepsTheShape) {
  const NurbsSurface s = surface(1);
  for (Direction d : {Direction::kU, Direction::kV}) {
    const auto [low, high] = split(s, d, 0.43);
    EXPECT_LE(test::max_surface_difference(low, s), kShape * test::net_size(s));
    EXPECT_LE(test::max_surface_difference(high, s), kShape * test::net_size(s));
  }
  EXPECT_THROW(split(s, Direction::kU, 1.0), Error);
}

TEST_P(SurfaceOperations, BezierPatchesTileTheDomain) {
  const NurbsSurface s = surface(2);
  const auto patches = bezier_patches(s);
  const std::size_t spans_u = interior_breaks(s.knots_u(), s.degree_u()).size() + 1;
  const std::size_t spans_v = interior_breaks(s.knots_v(), s.degree_v()).size() + 1;
  ASSERT_EQ(patches.size(), spans_u * spans_v);
  double area = 0.0;
  for (const BezierPatch& p : patches) {
    area += (p.u1() - p.u0()) * (p.v1() - p.v0());
    const NurbsSurface as = p.to_nurbs();
    EXPECT_LE(test::max_surface_difference(as, s, 21), kShape * test::net_size(s));
    // de Casteljau evaluation agrees with the B-spline evaluation.
    const double u = 0.3 * p.u0() + 0.7 * p.u1();
    const double v = 0.6 * p.v0() + 0.4 * p.v1();
    EXPECT_LE((p.evaluate(u, v) - s.evaluate(u, v)).norm(), kShape * test::net_size(s));
  }
  EXPECT_NEAR(area, 1.0, 1e-15);
}

TEST_P(SurfaceOperations, DegreeElevation) {
  const NurbsSurface s = surface(3);
  for (Direction d : {Direction::kU, Direction::kV}) {
    const NurbsSurface e = elevate_degree(s, d, 1);
    EXPECT_EQ(e.degree(d), s.degree(d) + 1);
    EXPECT_LE(test::max_surface_difference(s, e), kShape * test::net_size(s));
  }
}

TEST_P(SurfaceOperations, ReversalReparametrisationAndSwap) {
  const NurbsSurface s = surface(4);
  const NurbsSurface r = reversed(s, Direction::kV);
  EXPECT_LE(test::max_surface_difference(s, r, 51, [](Vec2 uv) { return Vec2(uv.x(), 1.0 - uv.y()); }),
            kShape * test::net_size(s));
  const NurbsSurface m = reparametrized(s, Direction::kU, 2.0, 4.0);
  EXPECT_LE(test::max_surface_difference(s, m, 51, [](Vec2 uv) { return Vec2(2.0 + 2.0 * uv.x(), uv.y()); }),
            kShape * test::net_size(s));
  const NurbsSurface w = swapped_uv(s);
  EXPECT_LE(test::max_surface_difference(s, w, 51, [](Vec2 uv) { return Vec2(uv.y(), uv.x()); }),
            1e-15 * test::net_size(s));
  EXPECT_NEAR(s.normal(0.3, 0.6).dot(w.normal(0.6, 0.3)), -1.0, 1e-12);
}

TEST_P(SurfaceOperations, PeriodicInUBecomesClamped) {
  const auto [pu, pv] = GetParam();
  const int nu = pu + 4;
  const int nv = pv + 3;
  test::Rng rng(static_cast<unsigned>(pu * 7 + pv));
  std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2);
  std::vector<Vec4> net;
  for (int i = 0; i < nu * nv; ++i) {
    const double w = weight(rng);
    net.emplace_back(w * coord(rng), w * coord(rng), w * coord(rng), w);
  }
  SurfaceKnots ku{pu, {}, true};
  for (int i = 0; i <= nu; ++i) ku.knots.push_back(i * 0.25);
  SurfaceKnots kv{pv, test::random_knots(rng, pv, nv, 1), false};
  const NurbsSurface s = clamped_surface(ku, kv, nu, nv, net);
  EXPECT_DOUBLE_EQ(s.first_u(), 0.0);
  EXPECT_DOUBLE_EQ(s.last_u(), nu * 0.25);
  // Closed in u: the seam matches in position and first derivative.
  for (double v : {0.1, 0.5, 0.9}) {
    const SurfaceD1 a = s.evaluate_d1(s.first_u(), v);
    const SurfaceD1 b = s.evaluate_d1(s.last_u(), v);
    EXPECT_LE((a.point - b.point).norm(), 1e-13 * test::net_size(s));
    if (pu > 1) {
      EXPECT_LE((a.du - b.du).norm(), 1e-11 * (1 + a.du.norm()));
    }
  }
  // A net whose size disagrees with the counts is refused.
  EXPECT_THROW(clamped_surface(ku, kv, nu, nv + 1, net), Error);
}

INSTANTIATE_TEST_SUITE_P(Degrees, SurfaceOperations,
                         ::testing::Values(std::pair{1, 1}, std::pair{2, 3}, std::pair{3, 3}, std::pair{5, 2},
                                           std::pair{4, 4}));

TEST(Extrusion, ACircleExtrudedIsACylinderAtEveryDegreeAndSpanCountAcross) {
  const NurbsCurve3 c = circle<3>(Vec3(1, 2, 3), Vec3::UnitX(), Vec3::UnitY(), 0.7);
  const Vec3 d(0.0, 0.0, 2.5);
  for (int degree = 1; degree <= 3; ++degree) {
    for (int spans = 1; spans <= 4; spans += 3) {
      const NurbsSurface s = extrusion(c, d, degree, spans);
      EXPECT_EQ(s.degree_v(), degree);
      EXPECT_EQ(s.count_v(), degree + spans);
      for (int a = 0; a <= 12; ++a) {
        for (int b = 0; b <= 6; ++b) {
          const double u = c.first_param() + (c.last_param() - c.first_param()) * a / 12, v = b / 6.0;
          const Vec3 p = s.evaluate(u, v);
          EXPECT_NEAR((p - Vec3(1, 2, p.z())).norm(), 0.7, 1e-14) << degree << " " << spans;
          EXPECT_NEAR(p.z(), 3 + 2.5 * v, 1e-14);
          EXPECT_LE((p - c.evaluate(u) - v * d).norm(), 1e-14);
        }
      }
    }
  }
  EXPECT_THROW(extrusion(c, Vec3::Zero()), Error);
  EXPECT_THROW(extrusion(c, d, 0), Error);
}

// A rational circle in a tilted parallelogram, on a plane patch of domain [2, 5] x [-1, 3]:
// its preimage traces it at every parameter, and its image is the circle again.
TEST(CurveOnSurface, APlanarCurvesPreimageTracesItAtTheSameParameter) {
  const Vec3 origin(0.5, -1.0, 2.0), du(0.3, 0.4, 0.0), dv(-0.1, 0.2, 0.7);
  const NurbsSurface plane(1, 1, {2, 2, 5, 5}, {-1, -1, 3, 3}, 2, 2,
                           {origin, origin + 4.0 * dv, origin + 3.0 * du, origin + 3.0 * du + 4.0 * dv});
  const Vec3 x = du.normalized(), y = (dv - dv.dot(x) * x).normalized();
  const NurbsCurve3 c = circle<3>(origin + 1.5 * du + 2.0 * dv, x, y, 0.2);
  const std::optional<NurbsCurve2> p = affine_preimage(plane, c);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->knots(), c.knots());
  for (int i = 0; i <= 200; ++i) {
    const double t = c.first_param() + (c.last_param() - c.first_param()) * i / 200;
    const Vec2 uv = p->evaluate(t);
    EXPECT_LE((plane.evaluate(uv.x(), uv.y()) - c.evaluate(t)).norm(), 1e-14) << t;
  }
  const std::optional<NurbsCurve3> back = exact_image(plane, *p);
  ASSERT_TRUE(back.has_value());
  for (std::size_t k = 0; k < c.homogeneous_points().size(); ++k) {
    EXPECT_LE((back->homogeneous_points()[k] - c.homogeneous_points()[k]).norm(), 1e-14);
  }
  // A curved surface has no such preimage.
  const NurbsSurface bent(1, 1, {2, 2, 5, 5}, {-1, -1, 3, 3}, 2, 2,
                          {origin, origin + 4.0 * dv, origin + 3.0 * du, origin + 3.0 * du + 4.0 * dv + Vec3(0, 0, 0.1)});
  EXPECT_FALSE(affine_preimage(bent, c).has_value());
}

}  // namespace
}  // namespace brep::geom
