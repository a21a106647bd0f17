// Operations that change a curve's representation but not its shape, checked by dense sampling
// against the original on random rational curves of degrees 1-5 with multiple knots.
#include <gtest/gtest.h>

#include <numbers>

#include "base/error.hpp"
#include "geom/bounds.hpp"
#include "geom/circle.hpp"
#include "geom/clamping.hpp"
#include "geom/degree_elevation.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"
#include "tests/support/random_nurbs.hpp"
#include "tests/support/shape_compare.hpp"

namespace brep::geom {
namespace {

constexpr double kShape = 1e-13;  // relative to the control net's size

class CurveOperations : public ::testing::TestWithParam<int> {
 protected:
  NurbsCurve3 curve(int salt = 0) {
    test::Rng rng(static_cast<unsigned>(100 * GetParam() + salt));
    return test::random_curve<3>(rng, GetParam(), GetParam() + 8, true);
  }
};

TEST_P(CurveOperations, KnotInsertionKeepsTheShape) {
  const NurbsCurve3 c = curve();
  for (double u : {0.1, 0.33, 0.5, 0.871}) {
    const int room = c.degree() - multiplicity(c.knots(), u);
    const NurbsCurve3 d = insert_knot(c, u, room);
    EXPECT_EQ(d.size(), c.size() + room);
    EXPECT_EQ(multiplicity(d.knots(), u), c.degree());
    EXPECT_LE(test::max_curve_difference(c, d), kShape * test::net_size(c));
  }
  const std::vector<double> extra{0.05, 0.2, c.degree() > 1 ? 0.2 : 0.21, 0.61, 0.95};
  const NurbsCurve3 r = refine_knots(c, extra);
  EXPECT_EQ(r.size(), c.size() + 5);
  EXPECT_LE(test::max_curve_difference(c, r), kShape * test::net_size(c));
}

TEST_P(CurveOperations, InsertionPastTheDegreeIsRefused) {
  const NurbsCurve3 c = curve();
  EXPECT_THROW(insert_knot(c, 0.5, c.degree() + 1), Error);
  EXPECT_THROW(insert_knot(c, 1.5), Error);
  EXPECT_THROW(insert_knot(c, 0.0), Error);
}

TEST_P(CurveOperations, SplittingKeepsTheShape) {
  const NurbsCurve3 c = curve(1);
  for (double u : {0.01, 0.4, 0.73}) {
    const auto [left, right] = split(c, u);
    EXPECT_DOUBLE_EQ(left.last_param(), u);
    EXPECT_DOUBLE_EQ(right.first_param(), u);
    EXPECT_LE(test::max_curve_difference(left, c), kShape * test::net_size(c));
    EXPECT_LE(test::max_curve_difference(right, c), kShape * test::net_size(c));
  }
  EXPECT_THROW(split(c, 0.0), Error);
}

TEST_P(CurveOperations, BezierSegmentsCoverTheCurve) {
  const NurbsCurve3 c = curve(2);
  const auto segments = bezier_segments(c);
  EXPECT_EQ(segments.size(), interior_breaks(c.knots(), c.degree()).size() + 1);
  double expected_start = c.first_param();
  for (const auto& s : segments) {
    EXPECT_EQ(s.size(), c.degree() + 1);
    EXPECT_EQ(s.first_param(), expected_start);
    expected_start = s.last_param();
    EXPECT_LE(test::max_curve_difference(s, c, 201), kShape * test::net_size(c));
  }
  EXPECT_EQ(expected_start, c.last_param());
}

TEST_P(CurveOperations, DegreeElevationKeepsShapeAndContinuity) {
  const NurbsCurve3 c = curve(3);
  for (int times : {1, 2}) {
    const NurbsCurve3 e = elevate_degree(c, times);
    EXPECT_EQ(e.degree(), c.degree() + times);
    for (double b : interior_breaks(c.knots(), c.degree())) {
      EXPECT_EQ(multiplicity(e.knots(), b), multiplicity(c.knots(), b) + times);
    }
    EXPECT_LE(test::max_curve_difference(c, e), kShape * test::net_size(c));
  }
}

TEST_P(CurveOperations, ReversalAndReparametrisation) {
  const NurbsCurve3 c = curve(4);
  const NurbsCurve3 r = reversed(c);
  EXPECT_LE(test::max_curve_difference(c, r, 1001, [&](double u) { return c.first_param() + c.last_param() - u; }),
            kShape * test::net_size(c));
  const NurbsCurve3 m = reparametrized(c, -3.0, 7.5);
  EXPECT_EQ(m.first_param(), -3.0);
  EXPECT_EQ(m.last_param(), 7.5);
  EXPECT_LE(test::max_curve_difference(c, m, 1001, [](double u) { return -3.0 + 10.5 * u; }),
            kShape * test::net_size(c));
  EXPECT_THROW(reparametrized(c, 1.0, 1.0), Error);
}

TEST_P(CurveOperations, UnclampedBecomesClampedWithoutChange) {
  // An unclamped curve: uniform knots 0..n+p; its domain is [p, n]. The clamped form must
  // trace it there; compare against evaluating the unclamped form by hand (de Boor's sum).
  const int p = GetParam();
  const int n = p + 6;
  test::Rng rng(static_cast<unsigned>(p));
  std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2);
  std::vector<double> knots;
  for (int i = 0; i < n + p + 1; ++i) knots.push_back(i + 0.3 * coord(rng));
  std::sort(knots.begin(), knots.end());
  std::vector<Vec4> pts;
  for (int i = 0; i < n; ++i) {
    const double w = weight(rng);
    pts.emplace_back(w * coord(rng), w * coord(rng), w * coord(rng), w);
  }
  const NurbsCurve3 c = clamped_curve<3>(p, knots, pts);
  EXPECT_DOUBLE_EQ(c.first_param(), knots[static_cast<std::size_t>(p)]);
  EXPECT_DOUBLE_EQ(c.last_param(), knots[static_cast<std::size_t>(n)]);
  double size = 0;
  for (const auto& q : pts) size = std::max(size, (q.head<3>() / q[3]).norm());
  for (int s = 0; s <= 500; ++s) {
    const double u = c.first_param() + (c.last_param() - c.first_param()) * s / 500.0;
    double basis[kMaxDegree + 1];
    const int span = find_span(knots, p, u);
    basis_functions(knots, span, p, u, basis);
    Vec4 h = Vec4::Zero();
    for (int j = 0; j <= p; ++j) h += basis[j] * pts[static_cast<std::size_t>(span - p + j)];
    EXPECT_LE((c.evaluate(u) - h.head<3>() / h[3]).norm(), kShape * 2 * size);
  }
}

TEST_P(CurveOperations, PeriodicBecomesClampedAndClosesSmoothly) {
  const int p = GetParam();
  const int n = p + 5;
  test::Rng rng(static_cast<unsigned>(p + 50));
  std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2);
  std::vector<double> t{0.0};
  for (int i = 0; i < n; ++i) t.push_back(t.back() + 0.5 + weight(rng));
  std::vector<Vec4> poles;
  for (int i = 0; i < n; ++i) {
    const double w = weight(rng);
    poles.emplace_back(w * coord(rng), w * coord(rng), w * coord(rng), w);
  }
  const NurbsCurve3 c = periodic_curve<3>(p, t, poles);
  EXPECT_DOUBLE_EQ(c.first_param(), t.front());
  EXPECT_DOUBLE_EQ(c.last_param(), t.back());
  // Closed with C^(p-1) continuity across the joint.
  std::vector<Vec3> a(static_cast<std::size_t>(p)), b(static_cast<std::size_t>(p));
  c.derivatives(c.first_param(), p - 1, a.data());
  c.derivatives(c.last_param(), p - 1, b.data());
  for (int k = 0; k < p; ++k) {
    EXPECT_LE((a[static_cast<std::size_t>(k)] - b[static_cast<std::size_t>(k)]).norm(),
              1e-11 * std::pow(10.0, k) * (1 + a[static_cast<std::size_t>(k)].norm()))
        << "derivative " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees1To5, CurveOperations, ::testing::Range(1, 6));

}  // namespace
}  // namespace brep::geom

namespace brep::geom {
namespace {

// Found by fuzz/nurbs_fuzz: an interior knot of multiplicity p + 1 (a curve cut in two) made
// Bezier extraction index before its arrays.
TEST(BezierExtraction, ACurveCutByAFullMultiplicityKnot) {
  const NurbsCurve2 c(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1},
                      {Vec2(0, 0), Vec2(1, 1), Vec2(2, 0), Vec2(5, 5), Vec2(6, 6), Vec2(7, 5)});
  const std::vector<NurbsCurve2> pieces = bezier_segments(c);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].control_point(2), Vec2(2, 0));
  EXPECT_EQ(pieces[1].control_point(0), Vec2(5, 5));
  EXPECT_EQ(pieces[1].control_point(2), Vec2(7, 5));
}

// Found by brep stress: a cut a few ulps from a circle's knot at 3 pi / 2 left a span of 1e-15
// whose control points coincide, which OCCT refuses ("Knots interval values too close"). The
// split snaps to the knot: every span of the pieces is long, and the shape is kept.
TEST(Splitting, ACutAFewUlpsFromAKnotIsAtTheKnot) {
  const NurbsCurve3 c = circle<3>(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0);
  const double knot = 1.5 * 3.141592653589793;
  const double near = std::nextafter(std::nextafter(knot, 10.0), 10.0);
  const NurbsCurve3 piece = segment(c, 0.5, near);
  EXPECT_EQ(piece.last_param(), knot);
  const std::vector<double>& k = piece.knots();
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    EXPECT_TRUE(k[i + 1] == k[i] || k[i + 1] - k[i] > 1e-6) << "knots " << k[i] << " and " << k[i + 1];
  }
  EXPECT_LT((piece.evaluate(knot) - Vec3(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((piece.evaluate(2.0) - c.evaluate(2.0)).norm(), 1e-15);
  const auto [left, right] = split(c, near);
  EXPECT_EQ(left.last_param(), knot);
  EXPECT_EQ(right.first_param(), knot);
}

}  // namespace
}  // namespace brep::geom

namespace brep::geom {
namespace {

// A circle's own box is its square, inside the box of its control points (the middle points
// of its rational arcs lie off the circle; OCCT's 120-degree arcs put them at twice the
// radius): what a plane's patch is cut to on import.
TEST(ExtentBox, ACirclesBoxIsItsSquare) {
  for (const auto& [start, end] : {std::pair{0.0, 2 * std::numbers::pi}, {0.3, 2.0}, {-1.0, 4.0}}) {
    const NurbsCurve2 arc = circle_arc<2>(Vec2(1.0, -2.0), Vec2::UnitX(), Vec2::UnitY(), 3.0, start, end);
    const Box2 box = extent_box(arc);
    Box2 sampled;
    for (int k = 0; k <= 100000; ++k) sampled.extend(arc.evaluate(arc.first_param() + (arc.last_param() - arc.first_param()) * k / 100000.0));
    EXPECT_LT((box.min - sampled.min).norm(), 1e-9) << start << " " << end;
    EXPECT_LT((box.max - sampled.max).norm(), 1e-9) << start << " " << end;
    // Never inside the curve's points: the extremes are found, not sampled.
    EXPECT_LE(box.min.x(), sampled.min.x());
    EXPECT_GE(box.max.x(), sampled.max.x());
    if (end - start > 2 * std::numbers::pi - 1e-9) {
      EXPECT_NEAR(box.min.x(), -2.0, 1e-14);
      EXPECT_NEAR(box.max.y(), 1.0, 1e-14);
    }
  }
}

}  // namespace
}  // namespace brep::geom
