#include "geom/curve_intersection.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geom/circle.hpp"
#include "geom/line_segment.hpp"
#include "geom/reparametrization.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

const double kPi = std::numbers::pi;

NurbsCurve2 circle2(const Vec2& c, double r) { return circle<2>(c, Vec2::UnitX(), Vec2::UnitY(), r); }

void expect_on_both(const NurbsCurve2& a, const NurbsCurve2& b, const CurveIntersections& r) {
  for (const CurveCrossing& c : r.crossings) {
    EXPECT_LE((a.evaluate(c.ta) - c.point).norm(), 1e-9);
    EXPECT_LE((b.evaluate(c.tb) - c.point).norm(), 1e-9);
  }
}

TEST(CurveIntersection, LinesCrossOnce) {
  const NurbsCurve2 a = line_segment<2>(Vec2(0, 0), Vec2(2, 2));
  const NurbsCurve2 b = line_segment<2>(Vec2(0, 2), Vec2(2, 0), 3.0, 5.0);
  const CurveIntersections r = intersect(a, b);
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_LE((r.crossings[0].point - Vec2(1, 1)).norm(), 1e-12);
  EXPECT_NEAR(r.crossings[0].ta, 0.5, 1e-12);
  EXPECT_NEAR(r.crossings[0].tb, 4.0, 1e-12);
  EXPECT_FALSE(r.crossings[0].tangent);
  EXPECT_TRUE(intersect(a, line_segment<2>(Vec2(3, 0), Vec2(4, 1))).crossings.empty());
}

TEST(CurveIntersection, LineThroughAndAlongACircle) {
  const NurbsCurve2 c = circle2(Vec2(1, 2), 2.0);
  // y = 3 cuts the circle at x = 1 -+ sqrt(3).
  const CurveIntersections r = intersect(c, line_segment<2>(Vec2(-5, 3), Vec2(5, 3)));
  expect_on_both(c, line_segment<2>(Vec2(-5, 3), Vec2(5, 3)), r);
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_NEAR(r.crossings[0].point.x(), 1 + std::sqrt(3.0), 1e-10);  // sorted by the circle's angle
  EXPECT_NEAR(r.crossings[1].point.x(), 1 - std::sqrt(3.0), 1e-10);
  // y = 4 touches the top.
  const CurveIntersections t = intersect(c, line_segment<2>(Vec2(-5, 4), Vec2(5, 4)));
  ASSERT_EQ(t.crossings.size(), 1u);
  EXPECT_TRUE(t.crossings[0].tangent);
  EXPECT_LE((t.crossings[0].point - Vec2(1, 4)).norm(), 1e-6);  // the distance's minimum, not a double root
  EXPECT_NEAR(t.crossings[0].ta, kPi / 2, 1e-6);
}

TEST(CurveIntersection, CirclesMeetInTwoPointsOrTouch) {
  const NurbsCurve2 a = circle2(Vec2(0, 0), 2.0);
  const NurbsCurve2 b = circle2(Vec2(3, 0), 1.5);
  const double x = (9.0 + 4.0 - 2.25) / 6.0, y = std::sqrt(4.0 - x * x);
  const CurveIntersections r = intersect(a, b);
  expect_on_both(a, b, r);
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_LE((r.crossings[0].point - Vec2(x, y)).norm(), 1e-10);
  EXPECT_LE((r.crossings[1].point - Vec2(x, -y)).norm(), 1e-10);
  const CurveIntersections t = intersect(a, circle2(Vec2(3.5, 0), 1.5));
  ASSERT_EQ(t.crossings.size(), 1u);
  EXPECT_TRUE(t.crossings[0].tangent);
  EXPECT_LE((t.crossings[0].point - Vec2(2, 0)).norm(), 1e-6);
}

// Concentric circles ten tolerances apart: boxes overlap down to pieces as small as the gap
// (millions of pairs); the pieces' fat lines part them once they are flat (some ten thousand).
// Nothing in common; at a tenth of the tolerance apart, one overlap of the whole circle.
TEST(CurveIntersection, ConcentricCirclesAFewTolerancesApartDoNotMeet) {
  CurveIntersectionOptions o;
  o.tolerance = 1e-7;
  o.max_pairs = 100000;  // boxes alone would need millions
  const NurbsCurve2 inner = circle2(Vec2(0.5, -0.25), 1.0);
  const CurveIntersections apart = intersect(inner, circle2(Vec2(0.5, -0.25), 1.0 + 1e-6), o);
  EXPECT_TRUE(apart.crossings.empty());
  EXPECT_TRUE(apart.overlaps.empty());
  const CurveIntersections near = intersect(inner, circle2(Vec2(0.5, -0.25), 1.0 + 1e-8), o);
  EXPECT_TRUE(near.crossings.empty());
  ASSERT_EQ(near.overlaps.size(), 1u);
  EXPECT_NEAR(near.overlaps[0].ta1 - near.overlaps[0].ta0, inner.last_param() - inner.first_param(), 1e-9);
}

TEST(CurveIntersection, ArcOfTheSameCircleIsAnOverlap) {
  const NurbsCurve2 whole = circle2(Vec2(0, 0), 1.0);
  const NurbsCurve2 arc = reparametrized(circle_arc<2>(Vec2(0, 0), Vec2::UnitX(), Vec2::UnitY(), 1.0, 0.5, 2.0), 10, 20);
  const CurveIntersections r = intersect(whole, arc);
  EXPECT_TRUE(r.crossings.empty());
  ASSERT_EQ(r.overlaps.size(), 1u);
  const CurveOverlap& o = r.overlaps[0];
  // The whole circle's parameter is the angle at its knots; the ends are where the arc ends.
  EXPECT_LE((whole.evaluate(o.ta0) - Vec2(std::cos(0.5), std::sin(0.5))).norm(), 1e-9);
  EXPECT_LE((whole.evaluate(o.ta1) - Vec2(std::cos(2.0), std::sin(2.0))).norm(), 1e-9);
  EXPECT_NEAR(o.tb0, 10.0, 1e-9);
  EXPECT_NEAR(o.tb1, 20.0, 1e-9);
}

// Crossings of random cubics against a brute-force intersection of dense polylines.
TEST(CurveIntersection, RandomCubicsAgreeWithPolylines) {
  test::Rng rng(3);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const NurbsCurve2 a = test::random_curve<2>(rng, 3, 7, trial % 2 == 0, 1);
    const NurbsCurve2 b = test::random_curve<2>(rng, 3, 7, trial % 3 == 0, 1);
    const CurveIntersections r = intersect(a, b);
    expect_on_both(a, b, r);
    const int n = 4000;
    std::vector<Vec2> pa, pb;
    for (int k = 0; k <= n; ++k) {
      pa.push_back(a.evaluate(a.first_param() + (a.last_param() - a.first_param()) * k / n));
      pb.push_back(b.evaluate(b.first_param() + (b.last_param() - b.first_param()) * k / n));
    }
    std::vector<Vec2> brute;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Vec2 d1 = pa[i + 1] - pa[i], d2 = pb[j + 1] - pb[j], e = pb[j] - pa[i];
        const double den = d1.x() * d2.y() - d1.y() * d2.x();
        if (std::abs(den) < 1e-300) continue;
        const double s = (e.x() * d2.y() - e.y() * d2.x()) / den, t = (e.x() * d1.y() - e.y() * d1.x()) / den;
        if (s >= 0 && s < 1 && t >= 0 && t < 1) brute.push_back(pa[i] + s * d1);
      }
    }
    // Where no two brute-force crossings are close (no tangency the polylines blur), the counts
    // agree and every crossing has its twin.
    bool separated = true;
    for (std::size_t i = 0; i < brute.size(); ++i) {
      for (std::size_t j = i + 1; j < brute.size(); ++j) separated = separated && (brute[i] - brute[j]).norm() > 1e-2;
    }
    if (!separated || !r.overlaps.empty()) continue;
    ASSERT_EQ(r.crossings.size(), brute.size()) << "trial " << trial;
    for (const Vec2& p : brute) {
      double best = 1e300;
      for (const CurveCrossing& c : r.crossings) best = std::min(best, (c.point - p).norm());
      EXPECT_LE(best, 1e-4) << "trial " << trial;  // the polylines' own error at shallow crossings
    }
    compared += static_cast<int>(brute.size());
  }
  EXPECT_GT(compared, 40);
}

TEST(CurveIntersection, CrossingsOnKnotsAreFoundOnce) {
  // y = 2 crosses the circle exactly at its knots (angles 0 and pi).
  const NurbsCurve2 c = circle2(Vec2(1, 2), 2.0);
  const NurbsCurve2 line = line_segment<2>(Vec2(-4, 2), Vec2(6, 2));
  const CurveIntersections r = intersect(c, line);
  ASSERT_EQ(r.crossings.size(), 2u);
  EXPECT_LE((r.crossings[0].point - Vec2(3, 2)).norm(), 1e-12);
  EXPECT_LE((r.crossings[1].point - Vec2(-1, 2)).norm(), 1e-12);
  EXPECT_FALSE(r.crossings[0].tangent);
}

// Newton from the middles of a pair of pieces may settle on a crossing outside them; the one
// the pair holds must still be found (found among random cubics: this one lost its middle
// crossing; a plane cap's arc lost a torus curve's second crossing the same way).
TEST(CurveIntersection, ACrossingNewtonLeavesThePairForIsNotLost) {
  const NurbsCurve2 line = line_segment<2>(Vec2(-1.5, -0.14543030561923409), Vec2(1.5, -0.012984026799491621));
  const std::vector<Vec2> points{{-0.82687552467631109, 0.73900798180804506}, {-0.67010626058275335, -0.89299893340434833},
                                 {-0.072241704037780727, 0.17144916667191135}, {0.27130814064205699, 0.19384811696250637},
                                 {0.52317084620561816, 0.4659796369474829},    {0.89467717630960353, -0.66063544981571454}};
  const NurbsCurve2 cubic(3, {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1}, points);
  // The cubic's side of the line changes sign this often along it.
  const Vec2 o = line.evaluate(line.first_param()), d = (line.evaluate(line.last_param()) - o).normalized();
  int changes = 0;
  double previous = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const Vec2 p = cubic.evaluate(i / 20000.0) - o;
    const double side = d.x() * p.y() - d.y() * p.x();
    if (i > 0 && (side > 0) != (previous > 0)) ++changes;
    previous = side;
  }
  ASSERT_EQ(changes, 3);
  for (bool swapped : {false, true}) {
    const CurveIntersections r = swapped ? intersect(cubic, line) : intersect(line, cubic);
    EXPECT_EQ(r.crossings.size(), 3u) << swapped;
    swapped ? expect_on_both(cubic, line, r) : expect_on_both(line, cubic, r);
  }
}

// A part a few thousand tolerances across (stress seed 26 case 53: a cone's base circle of
// radius 2e-3 at the tolerance 1e-7): a chord's two crossings 9e-4 apart are two, where a floor
// of a thousand tolerances took them for one; the chord's ends, 1e-4 from the circle, do not
// snap onto it either.
TEST(CurveIntersection, TwoCrossingsOfASmallCircleAreTwo) {
  const double r = 2e-3, half = 4.5e-4, tol = 1e-7;
  const double y = std::sqrt(r * r - half * half);
  const NurbsCurve2 c = circle2(Vec2(0, 0), r);
  const NurbsCurve2 chord = line_segment<2>(Vec2(-half - 1e-4, y), Vec2(half + 1e-4, y));
  CurveIntersectionOptions o;
  o.tolerance = tol;
  const CurveIntersections x = intersect(chord, c, o);
  ASSERT_EQ(x.crossings.size(), 2u);
  EXPECT_LE((x.crossings[0].point - Vec2(-half, y)).norm(), 1e-2 * tol);
  EXPECT_LE((x.crossings[1].point - Vec2(half, y)).norm(), 1e-2 * tol);
  EXPECT_TRUE(x.overlaps.empty());
  expect_on_both(chord, c, x);
}

TEST(CurveIntersection, CollinearSegmentsOverlapEitherWay) {
  const NurbsCurve2 a = line_segment<2>(Vec2(0, 0), Vec2(2, 0));
  for (bool reversed : {false, true}) {
    const NurbsCurve2 b = reversed ? line_segment<2>(Vec2(3, 0), Vec2(1, 0)) : line_segment<2>(Vec2(1, 0), Vec2(3, 0));
    const CurveIntersections r = intersect(a, b);
    EXPECT_TRUE(r.crossings.empty());
    ASSERT_EQ(r.overlaps.size(), 1u);
    EXPECT_NEAR(r.overlaps[0].ta0, 0.5, 1e-12);
    EXPECT_NEAR(r.overlaps[0].ta1, 1.0, 1e-12);
    EXPECT_NEAR(r.overlaps[0].tb0, reversed ? 1.0 : 0.0, 1e-12);
    EXPECT_NEAR(r.overlaps[0].tb1, reversed ? 0.5 : 0.5, 1e-12);
  }
}

}  // namespace
}  // namespace brep::geom
