// The arc's angle-to-parameter map and curves carried through it, against the exact map.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/coordinate_map.hpp"
#include "geom/knot_vector.hpp"
#include "geom/line_segment.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

constexpr double kPi = std::numbers::pi;

// Past one turn too (occ/bottle.brep's thread lies on a cylinder from 0.12 to 12.45 radians).
TEST(UnitArcParameter, TheArcAtTheParameterIsAtTheAngle) {
  for (const auto& [start, end] :
       {std::pair{0.0, 2 * kPi}, {-1.0, 0.3}, {0.5, 0.5 + 1e-4}, {-kPi, 0.9 * kPi}, {0.12, 12.45}, {-3.0, 5.5 * kPi}}) {
    const NurbsCurve2 arc = circle_arc<2>(Vec2::Zero(), Vec2::UnitX(), Vec2::UnitY(), 1.0, start, end);
    double previous = -1e300;
    for (int k = 0; k <= 1000; ++k) {
      const double angle = start + (end - start) * k / 1000.0;
      const double t = unit_arc_parameter(start, end, angle);
      EXPECT_GE(t, arc.first_param() - 1e-15);
      EXPECT_LE(t, arc.last_param() + 1e-15);
      EXPECT_GT(t, previous) << "not increasing at " << angle;
      previous = t;
      EXPECT_LT((arc.evaluate(std::clamp(t, arc.first_param(), arc.last_param())) -
                 Vec2(std::cos(angle), std::sin(angle))).norm(), 1e-14)
          << "arc from " << start << " to " << end << " at angle " << angle;
    }
    for (double knot : interior_breaks(arc.knots(), 2)) EXPECT_NEAR(unit_arc_parameter(start, end, knot), knot, 1e-14);
  }
  EXPECT_THROW(unit_arc(0.0, (kMaxArcTurns + 0.5) * 2 * kPi), Error);
  EXPECT_THROW(unit_arc(1.0, 1.0), Error);
}

// The derivatives the Hermite fits of mapped_curve interpolate, against central differences,
// on both sides of a knot between pieces (where only the first derivative is continuous).
TEST(UnitArcParameter, ItsJetMatchesDifferencesOnEachPiece) {
  const double start = -1.0, end = 1.0 + kPi, h = 1e-4;
  for (double angle : {-0.9, 0.0, 0.5, 1.2, 2.0, 3.9}) {
    const auto f = [&](double a) { return unit_arc_parameter_jet(start, end, a, angle)[0]; };
    const std::array<double, 4> jet = unit_arc_parameter_jet(start, end, angle, angle);
    EXPECT_EQ(jet[0], unit_arc_parameter(start, end, angle));
    EXPECT_NEAR(jet[1], (f(angle + h) - f(angle - h)) / (2 * h), 1e-8) << angle;
    EXPECT_NEAR(jet[2], (f(angle + h) - 2 * f(angle) + f(angle - h)) / (h * h), 1e-6) << angle;
    const double h3 = 1e-2;  // the third difference loses more digits
    EXPECT_NEAR(jet[3],
                (f(angle + 2 * h3) - 2 * f(angle + h3) + 2 * f(angle - h3) - f(angle - 2 * h3)) / (2 * h3 * h3 * h3),
                1e-4)
        << angle;
  }
  const double knot = interior_breaks(unit_arc(start, end).knots, 2).front();
  const auto below = unit_arc_parameter_jet(start, end, knot, knot - 0.1);
  const auto above = unit_arc_parameter_jet(start, end, knot, knot + 0.1);
  EXPECT_NEAR(below[0], above[0], 1e-15);
  EXPECT_NEAR(below[1], above[1], 1e-14);
  EXPECT_GT(std::abs(below[2] - above[2]), 0.1) << "the pieces' second derivatives differ at their knot";
}

// The composed curve at parameter t, exactly.
Vec2 exact(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v, double t) {
  const Vec2 p = c.evaluate(t);
  return {u(p.x()), v(p.y())};
}

double deviation(const NurbsCurve2& mapped, const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v) {
  double worst = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = c.first_param() + (c.last_param() - c.first_param()) * k / 3000.0;
    worst = std::max(worst, (mapped.evaluate(t) - exact(c, u, v, t)).norm());
  }
  return worst;
}

TEST(MappedCurve, AHelixOnACylinderStaysWithinTheTolerance) {
  const CoordinateMap u = CoordinateMap::arc(0.0, 2 * kPi);
  const NurbsCurve2 helix = line_segment<2>(Vec2(0.0, 0.0), Vec2(2 * kPi, 3.0), 0.0, 1.0);
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    const NurbsCurve2 m = mapped_curve(helix, u, CoordinateMap::identity(), tol);
    EXPECT_LE(deviation(m, helix, u, CoordinateMap::identity()), tol) << tol;
    EXPECT_EQ(m.evaluate(0.0), exact(helix, u, CoordinateMap::identity(), 0.0));
    EXPECT_EQ(m.evaluate(1.0), exact(helix, u, CoordinateMap::identity(), 1.0));
    if (tol == 1e-9) {
      EXPECT_LT(interior_breaks(m.knots(), m.degree()).size() + 1, 40u) << "a helix over one turn needs few pieces";
    }
  }
}

TEST(MappedCurve, RandomRationalCurvesThroughTwoArcMaps) {
  const CoordinateMap u = CoordinateMap::arc(-1.0, 1.0 + kPi), v = CoordinateMap::arc(-0.5 * kPi, 0.5 * kPi);
  for (int trial = 0; trial < 20; ++trial) {
    test::Rng rng(static_cast<unsigned>(trial));
    NurbsCurve2 c = test::random_curve<2>(rng, 1 + trial % 4, 6 + trial % 5, trial % 2 == 1);  // in [-1, 1]^2
    const NurbsCurve2 m = mapped_curve(c, u, v, 1e-10);
    EXPECT_LE(deviation(m, c, u, v), 1e-10) << "trial " << trial;
  }
}

TEST(MappedCurve, IsolinesAndIdentityCoordinatesAreExact) {
  const CoordinateMap u = CoordinateMap::arc(0.0, 2 * kPi);
  // Along the angle at a fixed height: the straight line between the mapped ends.
  const NurbsCurve2 circle = line_segment<2>(Vec2(2 * kPi, 1.0), Vec2(0.0, 1.0), 3.0, 5.0);
  const NurbsCurve2 m = mapped_curve(circle, u, CoordinateMap::identity(), 1e-9);
  EXPECT_EQ(m.degree(), 1);
  EXPECT_EQ(m.size(), 2);
  EXPECT_EQ(m.evaluate(3.0), Vec2(u(2 * kPi), 1.0));
  EXPECT_EQ(m.evaluate(5.0), Vec2(u(0.0), 1.0));
  // Along the height at a fixed angle: the same curve with the angle mapped.
  test::Rng rng(7);
  NurbsCurve2 wavy = test::random_curve<2>(rng, 3, 7, true);
  std::vector<Vec3> h = wavy.homogeneous_points();
  for (Vec3& p : h) p.x() = 0.7 * p.z();
  wavy = NurbsCurve2::from_homogeneous(3, wavy.knots(), h);
  const NurbsCurve2 along = mapped_curve(wavy, u, CoordinateMap::identity(), 1e-9);
  EXPECT_EQ(along.size(), wavy.size());
  EXPECT_LT(deviation(along, wavy, u, CoordinateMap::identity()), 1e-15);
}

TEST(MappedCurve, AToleranceOutOfReachIsAnError) {
  const CoordinateMap u = CoordinateMap::arc(0.0, 2 * kPi);
  const NurbsCurve2 helix = line_segment<2>(Vec2(0.0, 0.0), Vec2(2 * kPi, 3.0), 0.0, 1.0);
  try {
    mapped_curve(helix, u, CoordinateMap::identity(), 1e-30, 64);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotConverged);
    EXPECT_NE(std::string(e.what()).find("64 knot spans"), std::string::npos) << e.what();
  }
}

// A pcurve whose last span is a hook far shorter than the rest (OCCT's approximations end
// so): no Hermite span that short follows its derivatives, its chord does, joined C0.
TEST(MappedCurve, AHookInATinyLastSpanGetsItsChord) {
  const CoordinateMap u = CoordinateMap::arc(0.0, 2 * kPi);
  // Degree 3, the last span 1e-8 long and bent by 1e-12: its second derivative is ~1e4
  // off the rest, its points within the tolerance of the chord.
  const std::vector<Vec2> points{{0.5, 0.0}, {1.0, 0.5}, {1.5, 1.0}, {2.0, 1.5}, {2.0 + 2e-12, 1.5 - 2e-12},
                                 {2.0 + 1e-12, 1.5 + 3e-12}};
  const NurbsCurve2 c(3, {0, 0, 0, 0, 0.5, 1 - 1e-8, 1, 1, 1, 1}, points);
  const NurbsCurve2 m = mapped_curve(c, u, CoordinateMap::identity(), 1e-10);
  EXPECT_LE(deviation(m, c, u, CoordinateMap::identity()), 1e-10);
  EXPECT_LT((m.evaluate(1.0) - exact(c, u, CoordinateMap::identity(), 1.0)).norm(), 1e-14);
}

}  // namespace
}  // namespace brep::geom
