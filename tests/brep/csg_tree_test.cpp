#include "brep/csg_tree.hpp"
#include "brep/region_faces.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/adaptive_quadrature.hpp"
#include "geom/circle.hpp"
#include "geom/line_segment.hpp"

namespace brep {
namespace {

using geom::Vec2;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

TrimLoop circle_loop(const Vec2& c, double r, bool ccw = true) {
  TrimLoop l({TrimSegment{geom::circle<2>(c, Vec2(1, 0), Vec2(0, 1), r), {}}});
  return ccw ? l : l.reversed();
}

TrimLoop square_loop(const Vec2& lo, const Vec2& hi, bool ccw = true) {
  const Vec2 a = lo, b(hi.x(), lo.y()), c = hi, d(lo.x(), hi.y());
  TrimLoop l({{geom::line_segment<2>(a, b), {}},
              {geom::line_segment<2>(b, c), {}},
              {geom::line_segment<2>(c, d), {}},
              {geom::line_segment<2>(d, a), {}}});
  return ccw ? l : l.reversed();
}

TEST(TrimLoop, AreaAndWindingFollowTheCurves) {
  const TrimLoop c = circle_loop(Vec2(0.5, 0.5), 0.3);
  EXPECT_NEAR(c.signed_area(), kPi * 0.09, 1e-15);
  EXPECT_NEAR(c.reversed().signed_area(), -kPi * 0.09, 1e-15);
  // Points just inside and outside the exact circle, closer than any polyline would resolve.
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * kPi * k / 64 + 0.01;
    const Vec2 dir(std::cos(a), std::sin(a));
    EXPECT_EQ(c.winding_number(Vec2(0.5, 0.5) + (0.3 - 1e-7) * dir, kTol), 1);
    EXPECT_EQ(c.winding_number(Vec2(0.5, 0.5) + (0.3 + 1e-7) * dir, kTol), 0);
    EXPECT_EQ(c.winding_number(Vec2(0.5, 0.5) + 0.3 * dir, kTol), std::nullopt);
    EXPECT_NEAR(c.distance(Vec2(0.5, 0.5) + 0.5 * dir), 0.2, 1e-12);
  }
  EXPECT_EQ(c.reversed().winding_number(Vec2(0.5, 0.5), kTol), -1);
}

// Conic arcs closed by their chords: the closed form of their areas against adaptive
// quadrature of Green's integrand, for ellipses, parabolas' neighbours on both sides (where
// the closed form cancels and a series takes over) and hyperbolas, with end weights not 1.
TEST(TrimLoop, AConicArcsAreaAgreesWithQuadrature) {
  const Vec2 p0(0.3, -0.2), p1(1.4, 0.9), p2(-0.5, 1.1);
  for (double w : {0.2, 0.5, std::sqrt(0.5), 0.9, 0.97, 0.999, 1.0, 1.0001, 1.02, 1.2, 3.0, 20.0}) {
    for (double end : {1.0, 2.5}) {
      const double w0 = end, w2 = 1.0 / end, w1 = w;  // standard form weight w1 / sqrt(w0 w2) = w
      const geom::NurbsCurve2 arc = geom::NurbsCurve2::from_homogeneous(
          2, {0, 0, 0, 1, 1, 1}, {geom::Vec3(w0 * p0.x(), w0 * p0.y(), w0), geom::Vec3(w1 * p1.x(), w1 * p1.y(), w1),
                                  geom::Vec3(w2 * p2.x(), w2 * p2.y(), w2)});
      const TrimLoop loop({{arc, {}}, {geom::line_segment<2>(p2, p0), {}}});
      const double green = geom::integrate(
          [&](double t) {
            Vec2 d[2];
            arc.derivatives(t, 1, d);
            return 0.5 * (d[0].x() * d[1].y() - d[0].y() * d[1].x());
          },
          0.0, 1.0);
      const double chord = 0.5 * (p2.x() * p0.y() - p2.y() * p0.x());
      EXPECT_NEAR(loop.signed_area(), green + chord, 1e-14) << "w " << w << " end weight " << end;
      EXPECT_NEAR(loop.reversed().signed_area(), -(green + chord), 1e-14);
    }
  }
  // A circle's arc of 2a about the origin closed through the centre: the sector, a r^2.
  const double a = 1.1, r = 0.7;
  const geom::NurbsCurve2 arc = geom::NurbsCurve2::from_homogeneous(
      2, {0, 0, 0, 1, 1, 1},
      {geom::Vec3(r * std::cos(a), -r * std::sin(a), 1.0), geom::Vec3(r, 0.0, std::cos(a)),
       geom::Vec3(r * std::cos(a), r * std::sin(a), 1.0)});
  const Vec2 end = arc.evaluate(1.0), start = arc.evaluate(0.0);
  const TrimLoop sector({{arc, {}}, {geom::line_segment<2>(end, Vec2(0, 0)), {}}, {geom::line_segment<2>(Vec2(0, 0), start), {}}});
  EXPECT_NEAR(sector.signed_area(), a * r * r, 1e-15);
}

// A loop a millionth across, a thousand units from the domain's origin, against the same loop
// moved to the origin (the offsets are powers of two: the moved copy is exact), and a rectangle. Taken about the
// origin, its area would be the difference of terms a billion times larger than itself, and
// would keep about seven digits.
TEST(TrimLoop, ASmallLoopFarFromTheOriginKeepsItsAreasDigits) {
  const Vec2 far(1024.0, -768.0);
  const double h = std::ldexp(1.0, -20);
  const auto blob = [&](const Vec2& at) {
    // A polynomial cubic on a wobbly ring of control points (dyadic coordinates), closed where
    // it starts.
    std::vector<Vec2> points;
    const int ring[8][2] = {{4, 0}, {3, 3}, {0, 5}, {-3, 2}, {-4, 0}, {-2, -3}, {0, -4}, {3, -2}};
    for (int k = 0; k <= 8; ++k) points.push_back(at + h * Vec2(ring[k % 8][0], ring[k % 8][1]));
    const std::vector<double> knots{0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 6, 6, 6};
    return TrimLoop({TrimSegment{geom::NurbsCurve2(3, knots, points), {}}});
  };
  const double at_origin = blob(Vec2(0, 0)).signed_area(), there = blob(far).signed_area();
  ASSERT_GT(at_origin, 10 * h * h);
  EXPECT_NEAR(there / at_origin, 1.0, 1e-13);
  // A rectangle whose corners are not dyadic: its area from the corners' differences (exact).
  const Vec2 lo(1000.1, -700.3), hi = lo + Vec2(3e-6, 2e-6);
  EXPECT_NEAR(square_loop(lo, hi).signed_area() / ((hi.x() - lo.x()) * (hi.y() - lo.y())), 1.0, 1e-13);
}

TEST(CsgTree2D, NestedIslandsAndLakesAtAnyDepth) {
  // Island (square) > lake (circle) > island (small square) > lake (small circle), and a
  // second top island beside them.
  std::vector<TrimLoop> loops{square_loop(Vec2(0, 0), Vec2(4, 4)), circle_loop(Vec2(2, 2), 1.5, false),
                              square_loop(Vec2(1.5, 1.5), Vec2(2.5, 2.5)), circle_loop(Vec2(2, 2), 0.25, false),
                              square_loop(Vec2(5, 0), Vec2(6, 1))};
  const CsgTree2D t = CsgTree2D::from_handedness(loops, kTol);
  ASSERT_EQ(t.size(), 5);
  EXPECT_EQ(t.nodes()[0].depth, 0);
  EXPECT_EQ(t.nodes()[1].depth, 1);
  EXPECT_EQ(t.nodes()[2].depth, 2);
  EXPECT_EQ(t.nodes()[3].depth, 3);
  EXPECT_EQ(t.nodes()[4].depth, 0);
  EXPECT_EQ(t.nodes()[3].parent, 2);
  EXPECT_EQ(t.nodes()[2].parent, 1);
  EXPECT_EQ(t.nodes()[1].parent, 0);
  EXPECT_EQ(t.nodes()[0].children, std::vector<int>{1});
  EXPECT_EQ(t.classify(Vec2(0.2, 0.2), kTol), Containment::kIn);
  EXPECT_EQ(t.classify(Vec2(2, 0.9), kTol), Containment::kOut);   // in the lake
  EXPECT_EQ(t.classify(Vec2(1.6, 1.6), kTol), Containment::kIn);  // on the island in the lake
  EXPECT_EQ(t.classify(Vec2(2, 2), kTol), Containment::kOut);     // in the innermost lake
  EXPECT_EQ(t.classify(Vec2(5.5, 0.5), kTol), Containment::kIn);
  EXPECT_EQ(t.classify(Vec2(4.5, 0.5), kTol), Containment::kOut);
  EXPECT_EQ(t.classify(Vec2(4, 2), kTol), Containment::kOn);
  EXPECT_EQ(t.classify(Vec2(2, 0.5), kTol), Containment::kOn);  // on the lake's circle
  EXPECT_EQ(t.classify(Vec2(1.5, 2), kTol), Containment::kOn);  // on the inner island's edge
  const double area = 16 - kPi * 2.25 + 1 - kPi * 0.0625 + 1;
  EXPECT_NEAR(t.area(), area, 1e-13);
  // As connected faces: the square minus the lake, the small square minus the small lake, the
  // square beside them; together the same region.
  const std::vector<CsgTree2D> faces = region_faces(t, kTol);
  ASSERT_EQ(faces.size(), 3u);
  EXPECT_NEAR(faces[0].area(), 16 - kPi * 2.25, 1e-13);
  EXPECT_NEAR(faces[1].area(), 1 - kPi * 0.0625, 1e-13);
  EXPECT_NEAR(faces[2].area(), 1.0, 1e-13);
  for (const Vec2& p : {Vec2(0.2, 0.2), Vec2(2, 0.9), Vec2(1.6, 1.6), Vec2(2, 2), Vec2(5.5, 0.5), Vec2(4.5, 0.5)}) {
    int in = 0;
    for (const CsgTree2D& f : faces) in += f.classify(p, kTol) == Containment::kIn ? 1 : 0;
    EXPECT_EQ(in, t.classify(p, kTol) == Containment::kIn ? 1 : 0) << p.transpose();
  }
}

TEST(CsgTree2D, HandednessAndOddWindingAgree) {
  // The same nested loops, all counter-clockwise: the odd-winding rule orients them.
  std::vector<TrimLoop> loose{square_loop(Vec2(0, 0), Vec2(4, 4)), circle_loop(Vec2(2, 2), 1.5),
                              square_loop(Vec2(1.5, 1.5), Vec2(2.5, 2.5), false)};
  const CsgTree2D odd = CsgTree2D::from_odd_winding(loose, kTol);
  std::vector<TrimLoop> handed{square_loop(Vec2(0, 0), Vec2(4, 4)), circle_loop(Vec2(2, 2), 1.5, false),
                               square_loop(Vec2(1.5, 1.5), Vec2(2.5, 2.5))};
  const CsgTree2D hand = CsgTree2D::from_handedness(handed, kTol);
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const Vec2 p(0.1 * i + 0.013, 0.1 * j + 0.007);
      EXPECT_EQ(odd.classify(p, kTol), hand.classify(p, kTol)) << p.transpose();
    }
  }
  for (const CsgNode& n : odd.nodes()) EXPECT_EQ(n.loop.counter_clockwise(), n.island());
  EXPECT_NEAR(odd.area(), hand.area(), 1e-13);
  // Under the handedness rule, wrong orientations are an error that says which loop.
  try {
    CsgTree2D::from_handedness(loose, kTol);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trim loop 1"), std::string::npos) << e.what();
  }
}

TEST(CsgTree2D, LoopsTouchingAtAPoint) {
  // Two lakes touching each other at one point, and touching the island's boundary at a point.
  std::vector<TrimLoop> loops{square_loop(Vec2(0, 0), Vec2(4, 2)), circle_loop(Vec2(1, 1), 1.0, false),
                              circle_loop(Vec2(3, 1), 1.0, false)};
  const CsgTree2D t = CsgTree2D::from_handedness(loops, kTol);
  EXPECT_EQ(t.nodes()[1].parent, 0);
  EXPECT_EQ(t.nodes()[2].parent, 0);
  EXPECT_EQ(t.classify(Vec2(2, 1), kTol), Containment::kOn);       // the touching point
  EXPECT_EQ(t.classify(Vec2(2, 1.5), kTol), Containment::kIn);     // between the lakes
  // Near the touching point the circles are within y^2 / 2 of it: 1e-3 above is 5e-7 away.
  EXPECT_EQ(t.classify(Vec2(2, 1 + 1e-3), kTol), Containment::kIn);
  EXPECT_EQ(t.classify(Vec2(2, 1 + 1e-5), kTol), Containment::kOn);
  EXPECT_EQ(t.classify(Vec2(1.9, 1), kTol), Containment::kOut);
  EXPECT_NEAR(t.area(), 8 - 2 * kPi, 1e-13);
}

TEST(CsgTree2D, CrossingLoopsAreAnErrorNamingThem) {
  std::vector<TrimLoop> loops{square_loop(Vec2(0, 0), Vec2(4, 4)), circle_loop(Vec2(5, 5), 0.5),
                              circle_loop(Vec2(4, 2), 1.0, false)};
  try {
    CsgTree2D::from_handedness(loops, kTol);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trim loops 2 and 0 cross"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brep
