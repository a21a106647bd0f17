// The exact predicates and the constrained Delaunay triangulation of a domain.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "tess/domain_triangulation.hpp"
#include "tess/predicates.hpp"

namespace brep::tess {
namespace {

using geom::Vec2;

TEST(Predicates, OrientIsExactOnNearlyCollinearPoints) {
  EXPECT_GT(orient(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1)), 0);
  EXPECT_LT(orient(Vec2(0, 0), Vec2(1, 0), Vec2(0.5, -1)), 0);
  // 0.1 + 0.2 != 0.3 in doubles: points that look collinear but are not, and ones that are.
  EXPECT_EQ(orient(Vec2(0, 0), Vec2(1, 1), Vec2(0.5, 0.5)), 0);
  EXPECT_EQ(orient(Vec2(12, 12), Vec2(24, 24), Vec2(0.5, 0.5)), 0);
  const double tiny = std::nextafter(0.5, 1.0);
  EXPECT_GT(orient(Vec2(0, 0), Vec2(1, 1), Vec2(0.5, tiny)), 0);
  EXPECT_LT(orient(Vec2(0, 0), Vec2(1, 1), Vec2(tiny, 0.5)), 0);
  // Far from the origin, where the floating-point determinant is all rounding.
  const Vec2 a(1e15, 1e15), b(1e15 + 2, 1e15 + 2);
  EXPECT_EQ(orient(a, b, Vec2(1e15 + 1, 1e15 + 1)), 0);
  EXPECT_GT(orient(a, b, Vec2(1e15, 1e15 + 1)), 0);
}

TEST(Predicates, InCircleIsExactOnCocircularGridPoints) {
  // The corners of a grid cell are cocircular: exactly zero, so no flip ever cycles.
  EXPECT_EQ(in_circle(Vec2(0, 0), Vec2(0.1, 0), Vec2(0.1, 0.3), Vec2(0, 0.3)), 0);
  EXPECT_EQ(in_circle(Vec2(0.7, 0.2), Vec2(0.9, 0.2), Vec2(0.9, 0.6), Vec2(0.7, 0.6)), 0);
  EXPECT_GT(in_circle(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.5, 0.5)), 0);
  EXPECT_LT(in_circle(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(2, 2)), 0);
  const double nudge = std::nextafter(0.3, 1.0);
  EXPECT_LT(in_circle(Vec2(0, 0), Vec2(0.1, 0), Vec2(0.1, 0.3), Vec2(0, nudge)), 0);
}

double triangle_area(const DomainTriangulation& dt, int t) {
  const auto& tri = dt.triangle(t);
  const Vec2 a = dt.point(tri.v[0]), b = dt.point(tri.v[1]), c = dt.point(tri.v[2]);
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// Every triangle is counter-clockwise and its neighbour links are mutual.
void expect_consistent(const DomainTriangulation& dt) {
  for (int t = 0; t < dt.triangle_count(); ++t) {
    const auto& tri = dt.triangle(t);
    EXPECT_GT(triangle_area(dt, t), 0.0) << "triangle " << t;
    for (int i = 0; i < 3; ++i) {
      const int u = tri.n[static_cast<std::size_t>(i)];
      if (u < 0) continue;
      const auto& other = dt.triangle(u);
      EXPECT_TRUE(other.n[0] == t || other.n[1] == t || other.n[2] == t) << t << " -> " << u;
    }
  }
}

TEST(DomainTriangulation, RandomPointsAreDelaunay) {
  geom::Box2 box;
  box.extend(Vec2(0, 0));
  box.extend(Vec2(1, 1));
  DomainTriangulation dt(box);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(0.0, 1.0);
  for (int i = 0; i < 400; ++i) ASSERT_GE(dt.insert(Vec2(d(rng), d(rng)), dt.last_triangle()), 0);
  expect_consistent(dt);
  // Locally Delaunay across every edge: the far vertex is not inside the circumcircle.
  for (int t = 0; t < dt.triangle_count(); ++t) {
    const auto& tri = dt.triangle(t);
    for (int i = 0; i < 3; ++i) {
      const int u = tri.n[static_cast<std::size_t>(i)];
      if (u < 0) continue;
      const auto& other = dt.triangle(u);
      for (int v : other.v) {
        if (v == tri.v[0] || v == tri.v[1] || v == tri.v[2]) continue;
        EXPECT_LE(in_circle(dt.point(tri.v[0]), dt.point(tri.v[1]), dt.point(tri.v[2]), dt.point(v)), 0);
      }
    }
  }
}

TEST(DomainTriangulation, ConstraintsBoundASquareWithAHole) {
  geom::Box2 box;
  box.extend(Vec2(0, 0));
  box.extend(Vec2(1, 1));
  DomainTriangulation dt(box);
  // An outer square counter-clockwise and a circular lake clockwise, many points on each.
  std::vector<int> outer, lake;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    outer.push_back(dt.insert(Vec2(s, 0)));
  }
  for (int i = 0; i < n; ++i) outer.push_back(dt.insert(Vec2(1, static_cast<double>(i) / n)));
  for (int i = 0; i < n; ++i) outer.push_back(dt.insert(Vec2(1 - static_cast<double>(i) / n, 1)));
  for (int i = 0; i < n; ++i) outer.push_back(dt.insert(Vec2(0, 1 - static_cast<double>(i) / n)));
  const int m = 97;
  for (int i = 0; i < m; ++i) {
    const double a = -2.0 * std::numbers::pi * i / m;
    lake.push_back(dt.insert(Vec2(0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a))));
  }
  // Points that the constraints must cut across.
  for (int i = 0; i < 20; ++i) dt.insert(Vec2(0.5 + 0.31 * std::cos(i), 0.5 + 0.29 * std::sin(i)));
  for (const auto* loop : {&outer, &lake}) {
    for (std::size_t i = 0; i < loop->size(); ++i) {
      ASSERT_EQ(dt.constrain((*loop)[i], (*loop)[(i + 1) % loop->size()]), DomainTriangulation::ConstraintStatus::kOk);
    }
  }
  ASSERT_TRUE(dt.mark_inside());
  expect_consistent(dt);
  double inside = 0.0;
  for (int t = 0; t < dt.triangle_count(); ++t) {
    if (dt.triangle(t).inside) inside += triangle_area(dt, t);
  }
  // The square minus the polygon of the lake.
  const double lake_area = 0.5 * m * 0.09 * std::sin(2.0 * std::numbers::pi / m);
  EXPECT_NEAR(inside, 1.0 - lake_area, 1e-12);
}

TEST(DomainTriangulation, CrossingConstraintsAreReportedNotForced) {
  geom::Box2 box;
  box.extend(Vec2(0, 0));
  box.extend(Vec2(1, 1));
  DomainTriangulation dt(box);
  const int a = dt.insert(Vec2(0, 0)), b = dt.insert(Vec2(1, 1)), c = dt.insert(Vec2(0, 1)), d = dt.insert(Vec2(1, 0));
  ASSERT_EQ(dt.constrain(a, b), DomainTriangulation::ConstraintStatus::kOk);
  EXPECT_EQ(dt.constrain(c, d), DomainTriangulation::ConstraintStatus::kCrossesConstraint);
  const auto crossed = dt.crossed_constraint();
  EXPECT_TRUE((crossed[0] == a && crossed[1] == b) || (crossed[0] == b && crossed[1] == a));
}

TEST(DomainTriangulation, AConstraintThroughAVertexIsSplitThere) {
  geom::Box2 box;
  box.extend(Vec2(0, 0));
  box.extend(Vec2(2, 2));
  DomainTriangulation dt(box);
  const int a = dt.insert(Vec2(0, 0)), m = dt.insert(Vec2(1, 1)), b = dt.insert(Vec2(2, 2));
  dt.insert(Vec2(1.5, 0.2));
  dt.insert(Vec2(0.3, 1.7));
  ASSERT_EQ(dt.constrain(a, b), DomainTriangulation::ConstraintStatus::kOk);
  int fixed_at_m = 0;
  for (int t = 0; t < dt.triangle_count(); ++t) {
    const auto& tri = dt.triangle(t);
    for (int i = 0; i < 3; ++i) {
      if (!tri.fixed[static_cast<std::size_t>(i)]) continue;
      const int p = tri.v[static_cast<std::size_t>((i + 1) % 3)], q = tri.v[static_cast<std::size_t>((i + 2) % 3)];
      if (p == m || q == m) ++fixed_at_m;
    }
  }
  EXPECT_EQ(fixed_at_m, 4);  // a-m and m-b, each seen from both sides
}

}  // namespace
}  // namespace brep::tess
