// Surface/surface intersection against closed forms.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "geom/reparametrization.hpp"
#include "geom/revolution.hpp"
#include "geom/circle.hpp"
#include "geom/closest_point.hpp"
#include "ssi/meeting_point.hpp"
#include "ssi/ssi.hpp"
#include "tests/ssi/test_surfaces.hpp"

namespace brep::test {
namespace {

using geom::Vec2;


double ellipse_perimeter(double ea, double eb) {
  // Ramanujan's second approximation: exact to 1e-10 for these axis ratios.
  const double hh = std::pow((ea - eb) / (ea + eb), 2);
  return std::numbers::pi * (ea + eb) * (1 + 3 * hh / (10 + std::sqrt(4 - 3 * hh)));
}

// Largest |f(point)| over every branch point.
template <class F>
double worst_point(const ssi::SsiResult& r, F f) {
  double worst = 0.0;
  for (const ssi::SsiBranch& b : r.branches) {
    for (const ssi::SsiPoint& p : b.points) worst = std::max(worst, std::abs(f(p.point)));
  }
  return worst;
}

double total_length(const ssi::SsiResult& r) {
  double sum = 0.0;
  for (const ssi::SsiBranch& b : r.branches) {
    const std::size_t n = b.points.size();
    for (std::size_t k = 0; k + 1 < n + (b.closed ? 1 : 0); ++k) sum += (b.points[(k + 1) % n].point - b.points[k].point).norm();
  }
  return sum;
}

TEST(SsiTest, PlaneCutsSphereInACircle) {
  const auto sphere = geom::sphere_surface(Vec3::Zero(), 2.0);
  const auto plane = plane_surface(Vec3(-3, -3, 1), Vec3(6, 0, 0), Vec3(0, 6, 0));
  const ssi::SsiResult r = ssi::intersect(sphere, plane);
  expect_valid(sphere, plane, r);
  ASSERT_FALSE(r.branches.empty());
  const double rho = std::sqrt(3.0);
  EXPECT_LE(worst_point(r, [&](const Vec3& p) { return Vec2(p.x(), p.y()).norm() - rho; }), 1e-9);
  EXPECT_LE(worst_point(r, [&](const Vec3& p) { return p.z() - 1.0; }), 1e-9);
  EXPECT_NEAR(total_length(r), 2 * std::numbers::pi * rho, 1e-3);
  fmt::print("plane/sphere: {} branches, {} points, pairs {}, seeds {}\n", r.branches.size(), r.stats.points,
             r.stats.pairs, r.stats.seeds);
}

// The lengths of the curves the branches make once pieces cut at seams are joined.
std::vector<double> loop_lengths(const ssi::SsiResult& r) {
  const std::size_t n = r.branches.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (int j : {r.branches[i].start_joins, r.branches[i].end_joins}) {
      if (j >= 0) parent[find(i)] = find(static_cast<std::size_t>(j));
    }
  }
  std::vector<double> by_root(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const ssi::SsiBranch& b = r.branches[i];
    const std::size_t m = b.points.size();
    for (std::size_t k = 0; k + 1 < m + (b.closed ? 1 : 0); ++k) by_root[find(i)] += (b.points[(k + 1) % m].point - b.points[k].point).norm();
  }
  std::vector<double> lengths;
  for (std::size_t i = 0; i < n; ++i) {
    if (find(i) == i) lengths.push_back(by_root[i]);
  }
  std::sort(lengths.begin(), lengths.end());
  return lengths;
}

// The surface in the variants every case must survive: as made, reparametrised onto [3, 7]
// in both directions, and with u and v swapped and u reversed.
std::vector<geom::NurbsSurface> variants(const geom::NurbsSurface& s) {
  geom::NurbsSurface moved = geom::reparametrized(geom::reparametrized(s, geom::Direction::kU, 3, 7),
                                                  geom::Direction::kV, 3, 7);
  return {s, moved, geom::reversed(geom::swapped_uv(s), geom::Direction::kU)};
}

struct Expected {
  std::vector<double> loops;  // lengths of the joined curves, ascending
  double length_tolerance = 1e-3;
};

template <class F>
void check_case(const geom::NurbsSurface& a, const geom::NurbsSurface& b, F on_both, const Expected& want) {
  int variant = 0;
  for (const geom::NurbsSurface& va : variants(a)) {
    for (const geom::NurbsSurface& vb : {b, variants(b)[2]}) {
      SCOPED_TRACE(fmt::format("variant {}", variant++));
      const ssi::SsiResult r = ssi::intersect(va, vb);
      expect_valid(va, vb, r);
      EXPECT_LE(worst_point(r, on_both), 1e-9);
      const std::vector<double> got = loop_lengths(r);
      ASSERT_EQ(got.size(), want.loops.size());
      for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want.loops[k], want.length_tolerance);
    }
  }
}

TEST(SsiTest, TwoSpheresMeetInACircle) {
  const auto s1 = geom::sphere_surface(Vec3::Zero(), 2.0);
  const auto s2 = tilted_sphere(Vec3(2, 0, 0), 1.5, Vec3(0.3, 0.4, 0.5));
  const double a = (4.0 + 4.0 - 2.25) / 4.0, rho = std::sqrt(4.0 - a * a);
  EXPECT_NEAR(rho, 1.3905372163, 1e-9);
  check_case(
      s1, s2, [&](const Vec3& p) { return std::max(std::abs(p.x() - a), std::abs(Vec2(p.y(), p.z()).norm() - rho)); },
      {{2 * std::numbers::pi * rho}});
}

TEST(SsiTest, SlantedPlaneCutsCylinderInAnEllipse) {
  const auto cyl = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 1.0, -2.0, 2.0);
  const auto plane = plane_surface(Vec3(-1.5, -1.5, -1.5), Vec3(3, 0, 3), Vec3(0, 3, 0));
  const double perimeter = ellipse_perimeter(std::sqrt(2.0), 1.0);
  check_case(
      cyl, plane, [&](const Vec3& p) { return std::max(std::abs(Vec2(p.x(), p.y()).norm() - 1.0), std::abs(p.z() - p.x())); },
      {{perimeter}});
}

TEST(SsiTest, CoaxialCylindersDoNotMeet) {
  const auto c1 = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.0, 3.0);
  const auto c2 = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 2.0, -1.0, 2.0);
  const ssi::SsiResult r = ssi::intersect(c1, c2);
  EXPECT_TRUE(r.branches.empty());
  EXPECT_TRUE(r.nodes.empty());
}

TEST(SsiTest, PerpendicularCylindersMeetInTwoLoops) {
  const auto thin = cylinder_surface(Vec3(0, 0, -2), Vec3::UnitZ(), 0.5, 0.0, 4.0);
  const auto thick = cylinder_surface(Vec3(-2, 0, 0), Vec3::UnitX(), 1.0, 0.0, 4.0);
  // Loop length by quadrature over the thin cylinder's angle.
  double length = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double th = 2 * std::numbers::pi * (k + 0.5) / n;
    const double y = 0.5 * std::sin(th), z = std::sqrt(1 - y * y);
    const double dz = -y * 0.5 * std::cos(th) / z;
    length += std::sqrt(0.25 + dz * dz) * 2 * std::numbers::pi / n;
  }
  check_case(
      thin, thick,
      [&](const Vec3& p) {
        return std::max(std::abs(Vec2(p.x(), p.y()).norm() - 0.5), std::abs(Vec2(p.y(), p.z()).norm() - 1.0));
      },
      {{length, length}});
}

TEST(SsiTest, CylinderMeetsCoaxialConeInACircle) {
  const double alpha = 0.4;
  const auto cyl = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.0, 5.0);
  const auto cone = cone_surface(Vec3::Zero(), Vec3::UnitZ(), alpha, 0.5, 4.0);
  const double z = 1.0 / std::tan(alpha);
  check_case(
      cyl, cone, [&](const Vec3& p) { return std::max(std::abs(Vec2(p.x(), p.y()).norm() - 1.0), std::abs(p.z() - z)); },
      {{2 * std::numbers::pi}});
}

TEST(SsiTest, SphereCutsTorusInTwoCircles) {
  const auto torus = torus_surface(Vec3::Zero(), 3.0, 1.0);
  const auto sphere = geom::sphere_surface(Vec3::Zero(), 3.0, Vec3(1, 0, 0), Vec3(0, 1, 0));
  const double s = 17.0 / 6.0, z = std::sqrt(9.0 - s * s);
  EXPECT_NEAR(z, 0.9860132972, 1e-9);
  check_case(
      torus, sphere,
      [&](const Vec3& p) { return std::max(std::abs(Vec2(p.x(), p.y()).norm() - s), std::abs(std::abs(p.z()) - z)); },
      {{2 * std::numbers::pi * s, 2 * std::numbers::pi * s}});
}

TEST(SsiTest, TouchingSpheresMeetInOneTangentPoint) {
  const auto s1 = tilted_sphere(Vec3::Zero(), 1.0, Vec3(0.2, 0.3, 1));
  const auto s2 = geom::sphere_surface(Vec3(3, 0, 0), 2.0);
  const ssi::SsiResult r = ssi::intersect(s1, s2);
  EXPECT_TRUE(r.branches.empty());
  ASSERT_EQ(r.nodes.size(), 1u);
  EXPECT_EQ(r.nodes[0].kind, ssi::SsiNode::Kind::kTangentPoint);
  EXPECT_LE((r.nodes[0].at.point - Vec3(1, 0, 0)).norm(), 1e-7);
}

TEST(SsiTest, EqualPerpendicularCylindersCrossAtTwoSingularPoints) {
  const auto c1 = cylinder_surface(Vec3(0, 0, -2), Vec3::UnitZ(), 1.0, 0.0, 4.0);
  const auto c2 = cylinder_surface(Vec3(-2, 0, 0), Vec3::UnitX(), 1.0, 0.0, 4.0);
  for (const geom::NurbsSurface& a : variants(c1)) {
    const ssi::SsiResult r = ssi::intersect(a, c2);
    expect_valid(a, c2, r);
    EXPECT_LE(worst_point(r,
                          [](const Vec3& p) {
                            return std::max(std::abs(Vec2(p.x(), p.y()).norm() - 1), std::abs(Vec2(p.y(), p.z()).norm() - 1));
                          }),
              1e-9);
    // Two ellipses in the planes x = z and x = -z, crossing at (0, +-1, 0).
    EXPECT_NEAR(total_length(r), 2 * ellipse_perimeter(std::sqrt(2.0), 1.0), 1e-3);
    int crossings = 0;
    for (const ssi::SsiNode& n : r.nodes) {
      if (n.kind != ssi::SsiNode::Kind::kCrossing) continue;
      ++crossings;
      EXPECT_LE(std::min((n.at.point - Vec3(0, 1, 0)).norm(), (n.at.point - Vec3(0, -1, 0)).norm()), 1e-7);
      EXPECT_EQ(n.branches.size(), 4u);
    }
    EXPECT_EQ(crossings, 2);
  }
}

double rectangles_area(const std::vector<std::pair<Vec2, Vec2>>& rects) {
  double sum = 0.0;
  for (const auto& [lo, hi] : rects) sum += (hi - lo).prod();
  return sum;
}

bool all_tangential(const ssi::SsiResult& r) {
  for (const ssi::SsiBranch& b : r.branches) {
    if (b.tangential.size() != 1 || b.tangential[0] != std::pair<int, int>{0, static_cast<int>(b.points.size()) - 1}) {
      return false;
    }
  }
  return true;
}

TEST(SsiTest, SphereInCylinderOfItsRadiusTouchesAlongTheEquator) {
  const auto sphere = geom::sphere_surface(Vec3::Zero(), 1.0);
  const auto cyl = cylinder_surface(Vec3(0, 0, -2), Vec3::UnitZ(), 1.0, 0.0, 4.0);
  const ssi::SsiResult r = ssi::intersect(sphere, cyl);
  expect_valid(sphere, cyl, r);
  EXPECT_LE(worst_point(r, [](const Vec3& p) { return std::max(std::abs(p.z()), std::abs(p.norm() - 1)); }), 1e-9);
  const std::vector<double> loops = loop_lengths(r);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loops[0], 2 * std::numbers::pi, 1e-3);
  EXPECT_TRUE(all_tangential(r));
  EXPECT_TRUE(r.nodes.empty());
}

TEST(SsiTest, PlaneTouchesCylinderAlongALine) {
  const auto plane = plane_surface(Vec3(1, -2, -2), Vec3(0, 4, 0), Vec3(0, 0, 4));
  const auto cyl = cylinder_surface(Vec3(0, 0, -1), Vec3::UnitZ(), 1.0, 0.0, 2.0);
  const ssi::SsiResult r = ssi::intersect(plane, cyl);
  expect_valid(plane, cyl, r);
  EXPECT_LE(worst_point(r, [](const Vec3& p) { return std::max(std::abs(p.x() - 1), std::abs(p.y())); }), 1e-9);
  const std::vector<double> loops = loop_lengths(r);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loops[0], 2.0, 1e-9);
  EXPECT_TRUE(all_tangential(r));
}

TEST(SsiTest, SphereTouchesTorusAlongItsOuterEquator) {
  const auto torus = torus_surface(Vec3::Zero(), 3.0, 1.0);
  const auto sphere = tilted_sphere(Vec3::Zero(), 4.0, Vec3(0.1, 0.2, 1));
  const ssi::SsiResult r = ssi::intersect(torus, sphere);
  expect_valid(torus, sphere, r);
  EXPECT_LE(worst_point(r, [](const Vec3& p) { return std::max(std::abs(p.z()), std::abs(p.norm() - 4)); }), 1e-9);
  const std::vector<double> loops = loop_lengths(r);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loops[0], 8 * std::numbers::pi, 1e-3);
  EXPECT_TRUE(all_tangential(r));
}

TEST(SsiTest, PlaneThroughThePolesCutsTwoMeridians) {
  const auto sphere = geom::sphere_surface(Vec3::Zero(), 1.0);
  const auto plane = plane_surface(Vec3(-2, 0, -2), Vec3(4, 0, 0), Vec3(0, 0, 4));
  const ssi::SsiResult r = ssi::intersect(sphere, plane);
  expect_valid(sphere, plane, r);
  EXPECT_LE(worst_point(r, [](const Vec3& p) { return std::max(std::abs(p.y()), std::abs(p.norm() - 1)); }), 1e-9);
  // The circle x^2 + z^2 = 1: the meridian on the seam and the one opposite, joined at the poles.
  const std::vector<double> loops = loop_lengths(r);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loops[0], 2 * std::numbers::pi, 1e-3);
}

TEST(SsiTest, OverlappingCoplanarRectanglesAreARegion) {
  const auto a = plane_surface(Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 2, 0));
  const auto b = plane_surface(Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0));
  const ssi::SsiResult r = ssi::intersect(a, b);
  EXPECT_TRUE(r.branches.empty());
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_TRUE(r.regions[0].same_orientation);
  // The overlap is x in [1, 2]: u in [0.5, 1] on A and [0, 0.5] on B, the whole of v.
  EXPECT_NEAR(rectangles_area(r.regions[0].rectangles_a), 0.5, 1e-12);
  EXPECT_NEAR(rectangles_area(r.regions[0].rectangles_b), 0.5, 1e-12);
  for (const auto& [lo, hi] : r.regions[0].rectangles_a) EXPECT_GE(lo[0], 0.5 - 1e-12);
  for (const auto& [lo, hi] : r.regions[0].rectangles_b) EXPECT_LE(hi[0], 0.5 + 1e-12);
}

// Planes in one plane overlapping in a corner a quarter of each wide (`brep stress` seed 5
// case 32: a box's face on another's, facing it): too small for the 3 x 3 samples of the
// search to see, which traced a tangent curve zigzagging through it. Planes in one plane share
// a region or nothing, never a curve: no branch, facing either way; the region (found when
// asked for) is the corner; planes that only touch along an edge give nothing.
TEST(SsiTest, PlanesInOnePlaneOverlappingInACornerShareARegionAndNoCurve) {
  const auto a = plane_surface(Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 0.5, 0));
  for (const bool facing : {false, true}) {
    SCOPED_TRACE(facing ? "facing" : "same way");
    const auto b = facing ? plane_surface(Vec3(-0.75, -0.25, 0), Vec3(0, 0.5, 0), Vec3(1, 0, 0))
                          : plane_surface(Vec3(-0.75, -0.25, 0), Vec3(1, 0, 0), Vec3(0, 0.5, 0));
    ssi::SsiOptions quick;
    quick.partial_regions = false;
    const ssi::SsiResult fast = ssi::intersect(a, b, quick);
    EXPECT_TRUE(fast.branches.empty());
    EXPECT_TRUE(fast.regions.empty());
    const ssi::SsiResult r = ssi::intersect(a, b);
    EXPECT_TRUE(r.branches.empty());
    ASSERT_EQ(r.regions.size(), 1u);
    EXPECT_EQ(r.regions[0].same_orientation, !facing);
    // x, y in [0, 0.25]: u in [0, 0.25], v in [0, 0.5] on A, a region of 1/8 of its domain,
    // found as pieces inside it down to 1e-3 of the pair's size.
    const double area = rectangles_area(r.regions[0].rectangles_a);
    EXPECT_LE(area, 0.125 + 1e-12);
    EXPECT_GE(area, 0.125 - 0.01);
    for (const auto& [lo, hi] : r.regions[0].rectangles_a) EXPECT_LE(hi[0], 0.25 + 1e-12);
  }
  const auto beside = plane_surface(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0.5, 0));
  const ssi::SsiResult touching = ssi::intersect(a, beside);
  EXPECT_TRUE(touching.branches.empty());
  EXPECT_TRUE(touching.regions.empty());
}

TEST(SsiTest, SphereAndItsRotatedCopyCoincideEverywhere) {
  const auto a = geom::sphere_surface(Vec3::Zero(), 1.0);
  const auto b = tilted_sphere(Vec3::Zero(), 1.0, Vec3(1, 0.3, 0.2));
  const ssi::SsiResult r = ssi::intersect(a, b);
  EXPECT_TRUE(r.branches.empty());
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_TRUE(r.regions[0].same_orientation);
  // Every piece of each lies on the other: the rectangles tile both domains.
  EXPECT_NEAR(rectangles_area(r.regions[0].rectangles_a), 2 * std::numbers::pi * std::numbers::pi, 1e-9);
  EXPECT_NEAR(rectangles_area(r.regions[0].rectangles_b), 2 * std::numbers::pi * std::numbers::pi, 1e-9);
}

// A unit sphere sunk 1e-8 into a gently curved paraboloid at a generic place: a loop of
// radius about 1.5e-4, far below any grid, found through the contact leaf's deepest point.
TEST(SsiTest, TinyLoopIsFound) {
  std::vector<Vec3> net;
  const double c[3] = {1.0, -1.0, 1.0};  // (2s - 1)^2 in Bernstein form
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) net.emplace_back(-1.0 + i, -1.0 + j, 0.05 * (c[i] + c[j]));
  }
  const geom::NurbsSurface paraboloid(2, 2, {0, 0, 0, 1, 1, 1}, {0, 0, 0, 1, 1, 1}, 3, 3, net);
  const double x0 = 0.3, y0 = -0.2, depth = 1e-8;
  const Vec3 p0(x0, y0, 0.05 * (x0 * x0 + y0 * y0));
  const Vec3 n = Vec3(-0.1 * x0, -0.1 * y0, 1.0).normalized();
  const Vec3 x_axis(0, std::cos(0.3), std::sin(0.3));
  const auto sphere = geom::sphere_surface(Vec3(p0 + (1.0 - depth) * n), 1.0, Vec3::UnitX(), x_axis);
  const ssi::SsiResult r = ssi::intersect(paraboloid, sphere);
  expect_valid(paraboloid, sphere, r);
  ASSERT_EQ(r.branches.size(), 1u);
  EXPECT_TRUE(r.branches[0].closed);
  // Normal curvatures 1 (sphere) and about 0.1 (paraboloid): radius sqrt(2 depth / 0.9).
  const double radius = std::sqrt(2 * depth / 0.9);
  EXPECT_NEAR(loop_lengths(r)[0], 2 * std::numbers::pi * radius, 0.05 * 2 * std::numbers::pi * radius);
}

// Coaxial cylinder walls a short one inside a long one: the distance between them is the same
// everywhere they face, so sampling tells coincidence, offset and the band between apart (the
// search would subdivide both walls down to the tolerance: 18 s for ten tolerances).
TEST(SsiTest, CoaxialWallsAreCoincidentApartOrAmbiguousByTheirDistance) {
  const double r = 0.6, tol = 1e-7;
  const auto outer = [&](double gap) { return cylinder_surface(Vec3(0.1, 0.2, 0.3), Vec3(0.6, 0.0, 0.8), r + gap, 0.5, 1.5); };
  const auto inner = cylinder_surface(Vec3(0.1, 0.2, 0.3), Vec3(0.6, 0.0, 0.8), r, 0.0, 2.0);
  ssi::SsiOptions options;
  options.coincidence_distance = tol;
  options.apart_distance = 4 * tol;
  // Ten tolerances apart: no intersection, found at once.
  ssi::SsiResult far = ssi::intersect(inner, outer(10 * tol), options);
  EXPECT_TRUE(far.branches.empty());
  EXPECT_TRUE(far.regions.empty());
  EXPECT_EQ(far.ambiguous_offset, 0.0);
  EXPECT_LT(far.stats.pairs, 10);
  // A tenth of a tolerance: the short wall lies on the long one; its feet cover the long one's
  // middle (z from 0.5 to 1.5 of 0 to 2: v from 0.25 to 0.75), all the way round.
  ssi::SsiResult on = ssi::intersect(inner, outer(0.1 * tol), options);
  EXPECT_TRUE(on.branches.empty());
  ASSERT_EQ(on.regions.size(), 1u);
  EXPECT_TRUE(on.regions[0].same_orientation);
  ASSERT_EQ(on.regions[0].rectangles_a.size(), 1u);
  const auto [lo, hi] = on.regions[0].rectangles_a[0];
  EXPECT_NEAR(lo[1], 0.25, 1e-6);
  EXPECT_NEAR(hi[1], 0.75, 1e-6);
  EXPECT_NEAR(hi[0] - lo[0], 2 * std::numbers::pi, 1e-6);
  // Two tolerances: neither; the caller decides.
  ssi::SsiResult between = ssi::intersect(inner, outer(2 * tol), options);
  EXPECT_TRUE(between.branches.empty());
  EXPECT_NEAR(between.ambiguous_offset, 2 * tol, 1e-3 * tol);
  // Without an apart distance there is no band: two tolerances are apart.
  ssi::SsiOptions no_band;
  no_band.coincidence_distance = tol;
  const ssi::SsiResult apart = ssi::intersect(inner, outer(2 * tol), no_band);
  EXPECT_EQ(apart.ambiguous_offset, 0.0);
  EXPECT_TRUE(apart.branches.empty());
}

// Surfaces that cross, or face each other at distances that vary, are left to the search.
TEST(SsiTest, SurfacesThatAreNoOffsetsAreSearched) {
  ssi::SsiOptions options;
  options.coincidence_distance = 1e-7;
  options.apart_distance = 4e-7;
  // Walls of a tilted copy: near each other, at distances that vary along the axis.
  const auto a = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.0, 1.0);
  const auto b = cylinder_surface(Vec3(0, 0, 0), Vec3(0.05, 0, 1).normalized(), 1.001, 0.0, 1.0);
  const ssi::SsiResult r = ssi::intersect(a, b, options);
  EXPECT_EQ(r.ambiguous_offset, 0.0);
  EXPECT_TRUE(r.regions.empty());
  EXPECT_FALSE(r.branches.empty());  // the tilted wall crosses the upright one
  expect_valid(a, b, r, options);
}

// A face that crosses a plane near the plane's edge, facing it at one sample only (the rest of
// it lies past that edge), is no offset: a box's face cutting a plane cap in a short line was
// taken for a face 1.5e-3 away and its cut was lost (stress seed 10, case 21, step 10).
TEST(SsiTest, AFaceCrossingAPlaneNearItsEdgeIsNoOffset) {
  ssi::SsiOptions options;
  options.coincidence_distance = 1e-7;
  options.apart_distance = 4e-7;
  const auto plane = plane_surface(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY());
  // Its corner 1.5e-3 below the plane and inside it; its sides run past the plane's edge y = 1.
  const auto face = plane_surface(Vec3(0.5, 0.99, -0.0015), Vec3(0, 1, 0), Vec3(0, 0.7, 0.7));
  const ssi::SsiResult r = ssi::intersect(plane, face, options);
  EXPECT_EQ(r.ambiguous_offset, 0.0);
  EXPECT_TRUE(r.regions.empty());
  ASSERT_EQ(r.branches.size(), 1u);
  expect_valid(plane, face, r, options);
  // The line x = 0.5 from y = 0.9915 (where the face's side crosses the plane) to the edge.
  std::vector<double> ys{r.branches[0].points.front().uv_a.y(), r.branches[0].points.back().uv_a.y()};
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], 0.99 + 0.0015, 1e-9);
  EXPECT_NEAR(ys[1], 1.0, 1e-9);
  for (const ssi::SsiPoint& p : r.branches[0].points) EXPECT_NEAR(p.uv_a.x(), 0.5, 1e-9);
}

// A plane through a sphere's axis and its seam meets it in two meridians, the seam and the one
// opposite, pole to pole. Seam points came out on either copy of the seam and pole points with
// any longitude: the pcurves jumped across the domain and the fit strayed 0.05. Each meridian's
// pcurve is one longitude now, and both fit.
TEST(SsiTest, APlaneThroughASpheresSeamAndPolesGivesTwoMeridians) {
  const Vec3 axis = Vec3(0.2, -0.3, 1.0).normalized();
  const Vec3 x_axis = Vec3(1.0, 0.0, -0.2).normalized();
  const Vec3 seam = (x_axis - x_axis.dot(axis) * axis).normalized();
  const auto sphere = geom::sphere_surface(Vec3(0.1, 0.2, 0.3), 0.6, axis, x_axis);
  const auto plane = plane_surface(Vec3(0.1, 0.2, 0.3) - 1.0 * seam - 1.0 * axis, 2.0 * seam, 2.0 * axis);
  const ssi::SsiResult r = ssi::intersect(sphere, plane);
  expect_valid(sphere, plane, r);
  ASSERT_EQ(r.branches.size(), 2u);
  std::vector<double> longitudes;
  for (const ssi::SsiBranch& b : r.branches) {
    EXPECT_TRUE(b.fit_converged);
    const double u = b.points[b.points.size() / 2].uv_a[0];
    for (const ssi::SsiPoint& p : b.points) EXPECT_NEAR(p.uv_a[0], u, 1e-6);
    longitudes.push_back(u);
  }
  std::sort(longitudes.begin(), longitudes.end());
  // The seam (0 or 2 pi) and pi.
  EXPECT_NEAR(std::min(longitudes[0], std::abs(longitudes[1] - 2 * std::numbers::pi)), 0.0, 1e-6);
  EXPECT_TRUE(std::abs(longitudes[0] - std::numbers::pi) < 1e-6 || std::abs(longitudes[1] - std::numbers::pi) < 1e-6);
}

// A plane square with a ball's equator inscribed in it, the ball's seam through one of the
// points where the circle touches the square's edge: the step there crosses the seam and,
// by its prediction, the edge. Ended on the edge, Newton landed 7e-6 along the circle from the
// seam (where the curve is within the tolerance of the edge), and the branch did not join
// itself across the seam; at a fit of 1e-10 (smaller steps) it did so every time. It ends on
// the seam now, both ends at the point of contact, joined.
TEST(SsiTest, AnEquatorTouchingAPlanesEdgeOnTheSeamEndsOnTheSeam) {
  const auto sphere = geom::sphere_surface(Vec3(1, 1, 2), 1.0);
  const auto plane = plane_surface(Vec3(0, 0, 2), Vec3(2, 0, 0), Vec3(0, 2, 0));
  for (double fit : {1e-9, 1e-10}) {
    SCOPED_TRACE(fmt::format("fit {}", fit));
    ssi::SsiOptions options;
    options.fit_tolerance = fit;
    const ssi::SsiResult r = ssi::intersect(plane, sphere, options);
    expect_valid(plane, sphere, r, options);
    ASSERT_EQ(r.branches.size(), 1u);
    const ssi::SsiBranch& b = r.branches[0];
    EXPECT_EQ(b.start_joins, 0);
    EXPECT_EQ(b.end_joins, 0);
    for (const ssi::SsiPoint* p : {&b.points.front(), &b.points.back()}) {
      EXPECT_LE((p->point - Vec3(2, 1, 2)).norm(), 1e-9);
      EXPECT_NEAR(std::min(p->uv_b[0], 2 * std::numbers::pi - p->uv_b[0]), 0.0, 1e-9);
    }
    EXPECT_NEAR(loop_lengths(r).at(0), 2 * std::numbers::pi, 1e-3);  // chords
  }
}

// Parallel cylinders touching along a line that lies on A's seam, from B's bottom to A's top:
// the tangent branch must end on both boundaries exactly (it stopped 3e-7 and 5e-7 short: at
// B's end the correction started beyond B's domain, at A's end A's seam edge, along which the
// branch runs, was taken for the edge the step crossed).
TEST(SsiTest, ATangentLineAlongASeamEndsOnTheBoundaries) {
  const auto a = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), 1.0, 0.0, 2.0);
  const Vec3 seam = a.evaluate(a.first_u(), a.first_v()) - Vec3(0, 0, 0);  // at z = 0
  const auto b = cylinder_surface(1.6 * seam, Vec3::UnitZ(), 0.6, 0.3, 2.5);
  const ssi::SsiResult r = ssi::intersect(a, b);
  ASSERT_EQ(r.branches.size(), 1u);
  const ssi::SsiBranch& line = r.branches.front();
  EXPECT_TRUE(line.points.front().flags & ssi::kTangential);
  std::array<double, 2> z{line.points.front().point.z(), line.points.back().point.z()};
  std::sort(z.begin(), z.end());
  EXPECT_NEAR(z[0], 0.3, 1e-12);
  EXPECT_NEAR(z[1], 2.0, 1e-12);
  for (const ssi::SsiPoint& p : line.points) {
    EXPECT_NEAR((p.point - Vec3(seam.x(), seam.y(), p.point.z())).norm(), 0.0, 1e-9);
    EXPECT_TRUE(p.uv_a[0] == a.first_u() || p.uv_a[0] == a.last_u()) << p.uv_a[0];
  }
}

// The vertex where a cap plane's intersection with one cylinder ends on the rim of another,
// the two cylinders parallel and overlapping by 4e-6: the circles cross at 4e-3 rad, and a
// start 1e-6 off along the curve (the pcurves' fit error over that sine) is brought onto the
// common point of the three surfaces, and onto the rim circle drawn in the plane's domain.
TEST(SsiTest, ThreeSurfacesMeetAtTheirCommonPointWhereTwoOfThemCrossAtAShallowAngle) {
  const double r1 = 0.6, r2 = 0.4, d = r1 + r2 - 4e-6, h = 0.5;
  const auto plane = plane_surface(Vec3(-2, -2, h), Vec3(4, 0, 0), Vec3(0, 4, 0));
  const auto rim = cylinder_surface(Vec3::Zero(), Vec3::UnitZ(), r1, 0.0, 1.0);
  const auto wall = cylinder_surface(Vec3(d, 0, 0), Vec3::UnitZ(), r2, 0.0, 1.0);
  const double x = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
  const Vec3 exact(x, std::sqrt(r1 * r1 - x * x), h);
  // 1e-6 along the wall's circle from the exact point.
  const double a0 = std::atan2(exact.y(), exact.x() - d) + 1e-6 / r2;
  ssi::SsiPoint near;
  near.point = Vec3(d + r2 * std::cos(a0), r2 * std::sin(a0), h);
  near.uv_a = geom::Vec2((near.point.x() + 2) / 4, (near.point.y() + 2) / 4);
  const geom::SurfaceProjection on_wall = geom::closest_point(wall, near.point);
  near.uv_b = geom::Vec2(on_wall.u, on_wall.v);
  ASSERT_GT((near.point - exact).norm(), 9e-7);

  const std::optional<ssi::SsiPoint> by_surface = ssi::meet_surface(plane, wall, rim, near);
  ASSERT_TRUE(by_surface.has_value());
  EXPECT_LT((by_surface->point - exact).norm(), 1e-12);
  EXPECT_LT((plane.evaluate(by_surface->uv_a[0], by_surface->uv_a[1]) - exact).norm(), 1e-12);
  EXPECT_LT((wall.evaluate(by_surface->uv_b[0], by_surface->uv_b[1]) - exact).norm(), 1e-12);

  const auto rim_in_plane = geom::circle<2>(geom::Vec2(0.5, 0.5), geom::Vec2(1, 0), geom::Vec2(0, 1), r1 / 4);
  const std::optional<ssi::SsiPoint> by_curve = ssi::meet_curve_on_a(plane, wall, rim_in_plane, near);
  ASSERT_TRUE(by_curve.has_value());
  EXPECT_LT((by_curve->point - exact).norm(), 1e-12);

  // A third surface along the curve meets it nowhere near: nothing, not a point far off.
  const auto along = cylinder_surface(Vec3(d, 0, 0), Vec3::UnitZ(), r2 + 0.5, 0.0, 1.0);
  const std::optional<ssi::SsiPoint> none = ssi::meet_surface(plane, wall, along, near);
  EXPECT_FALSE(none.has_value());
}

}  // namespace
}  // namespace brep::test
