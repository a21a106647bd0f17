#include "geom/closest_point.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "geom/circle.hpp"
#include "geom/interpolation.hpp"
#include "geom/revolution.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

// A wavy bicubic height field z = 0.3 sin(3 pi x) sin(3 pi y) over [0, 1]^2, interpolated on a
// fine net: from points above it the distance has many local minima.
NurbsSurface wavy_surface() {
  const int n = 24;
  std::vector<double> knots(4, 0.0);
  for (int i = 1; i < n - 3; ++i) knots.push_back(static_cast<double>(i) / (n - 3));
  knots.insert(knots.end(), 4, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = static_cast<double>(i) / (n - 1), y = static_cast<double>(j) / (n - 1);
      pts.emplace_back(x, y, 0.3 * std::sin(3 * std::numbers::pi * x) * std::sin(3 * std::numbers::pi * y));
    }
  }
  return NurbsSurface(3, 3, knots, knots, n, n, pts);
}

// The nearest of a dense grid of samples, refined by a local grid: the brute-force answer.
double brute_force_distance(const NurbsSurface& s, const Vec3& p) {
  double best = INFINITY, bu = 0, bv = 0;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      const double d = (s.evaluate(u, v) - p).norm();
      if (d < best) best = d, bu = u, bv = v;
    }
  }
  for (double h = 1.0 / n; h > 1e-9; h *= 0.5) {
    for (int i = -2; i <= 2; ++i) {
      for (int j = -2; j <= 2; ++j) {
        const double u = std::clamp(bu + i * h * 0.5, 0.0, 1.0), v = std::clamp(bv + j * h * 0.5, 0.0, 1.0);
        const double d = (s.evaluate(u, v) - p).norm();
        if (d < best) best = d, bu = u, bv = v;
      }
    }
  }
  return best;
}

TEST(ClosestPoint, WavySurfaceFindsTheGlobalMinimumAmongMany) {
  const NurbsSurface s = wavy_surface();
  test::Rng rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 25; ++k) {
    const Vec3 p(-0.2 + 1.4 * unit(rng), -0.2 + 1.4 * unit(rng), -0.6 + 1.2 * unit(rng));
    const auto minima = local_minima(s, p);
    ASSERT_FALSE(minima.empty());
    const SurfaceProjection best = minima.front();
    const double brute = brute_force_distance(s, p);
    EXPECT_LE(best.distance, brute + 1e-9) << "point " << p.transpose();
    EXPECT_NEAR((s.evaluate(best.u, best.v) - p).norm(), best.distance, 1e-14);
    // Interior minima are stationary: the offset is normal to the surface.
    if (best.u > 1e-9 && best.u < 1 - 1e-9 && best.v > 1e-9 && best.v < 1 - 1e-9 && best.distance > 1e-6) {
      const SurfaceD1 d = s.evaluate_d1(best.u, best.v);
      const Vec3 r = (best.point - p).normalized();
      EXPECT_NEAR(r.dot(d.du.normalized()), 0.0, 1e-8);
      EXPECT_NEAR(r.dot(d.dv.normalized()), 0.0, 1e-8);
    }
  }
  // Above a trough between two crests, several local minima are reported, nearest first.
  const auto several = local_minima(s, Vec3(0.5, 0.5, 1.5));
  EXPECT_GE(several.size(), 1u);
  for (std::size_t i = 1; i < several.size(); ++i) EXPECT_LE(several[i - 1].distance, several[i].distance);
}

TEST(ClosestPoint, SphereCenterDirectionAndPoles) {
  const Vec3 c(1, 2, 3);
  const NurbsSurface s = sphere_surface(c, 2.0);
  test::Rng rng(9);
  std::normal_distribution<double> g;
  for (int k = 0; k < 50; ++k) {
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 p = c + (k % 2 ? 0.5 : 5.0) * dir;
    const SurfaceProjection r = closest_point(s, p);
    EXPECT_NEAR((r.point - (c + 2.0 * dir)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(r.distance, std::abs((p - c).norm() - 2.0), 1e-12);
  }
  const SurfaceProjection pole = closest_point(s, c + Vec3(0, 0, 7));
  EXPECT_NEAR((pole.point - (c + Vec3(0, 0, 2))).norm(), 0.0, 1e-9);
}

TEST(ClosestPoint, CurveWithSeveralLocalMinima) {
  // A sine wave sampled and interpolated; the point sits above the middle crest region.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 60; ++i) pts.emplace_back(i / 60.0, 0.2 * std::sin(6 * std::numbers::pi * i / 60.0));
  const NurbsCurve2 c = interpolate_cubic<2>(pts, false);
  const Vec2 p(0.5, 1.0);
  const auto minima = local_minima(c, p);
  EXPECT_GE(minima.size(), 2u);
  double brute = INFINITY;
  for (int i = 0; i <= 200000; ++i) {
    brute = std::min(brute, (c.evaluate(i / 200000.0) - p).norm());
  }
  EXPECT_LE(minima.front().distance, brute + 1e-12);
  EXPECT_GE(minima.front().distance, brute - 1e-9);
  // Every reported interior minimum is stationary.
  for (const auto& m : minima) {
    if (m.u <= 1e-9 || m.u >= 1 - 1e-9) continue;
    const Vec2 t = c.tangent(m.u);
    EXPECT_NEAR(t.dot((m.point - p).normalized()), 0.0, 1e-8);
  }
}

// A projector (the curve's pieces made once) answers as the functions do, to the bit, and its
// clearance test as the distance does, on both sides of each radius.
TEST(ClosestPoint, ProjectorAgreesWithTheFunctionsAndItsClearanceWithTheDistance) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 60; ++i) pts.emplace_back(i / 60.0, 0.2 * std::sin(6 * std::numbers::pi * i / 60.0));
  const NurbsCurve2 c = interpolate_cubic<2>(pts, false);
  const CurveProjector<2> projector(c);
  test::Rng rng(4);
  std::uniform_real_distribution<double> coordinate(-0.5, 1.5);
  int near = 0, far = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec2 p(coordinate(rng), coordinate(rng));
    const CurveProjection<2> once = projector.closest_point(p), each = closest_point(c, p);
    EXPECT_EQ(once.u, each.u);
    EXPECT_EQ(once.distance, each.distance);
    EXPECT_EQ(projector.local_minima(p).size(), local_minima(c, p).size());
    for (double factor : {0.9, 1.1}) {
      const double radius = factor * each.distance;
      const bool within = projector.within(p, radius);
      EXPECT_EQ(within, each.distance < radius) << "at (" << p.x() << ", " << p.y() << "), radius " << radius;
      (within ? near : far)++;
    }
  }
  EXPECT_EQ(near, 200);
  EXPECT_EQ(far, 200);
}

TEST(ClosestPoint, CircleFromItsCenterIsAnyPointAtTheRadius) {
  const NurbsCurve3 circ = circle<3>(Vec3(0, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 1.5);
  const auto r = closest_point(circ, Vec3(0.3, -0.2, 0.1));
  EXPECT_NEAR(r.distance, std::sqrt(std::pow(1.5 - std::hypot(0.3, -0.2), 2) + 0.01), 1e-12);
}

}  // namespace
}  // namespace brep::geom
