#include "geom/interpolation.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

std::vector<Vec3> wobbly_loop(int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n + 0.1 * std::sin(5.0 * i);
    pts.emplace_back((2 + 0.3 * std::cos(3 * a)) * std::cos(a), (1 + 0.2 * std::sin(2 * a)) * std::sin(a),
                     0.4 * std::sin(a));
  }
  return pts;
}

TEST(Interpolation, CentripetalParametersFollowSquareRootChords) {
  const std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(1, 4), Vec2(1, 13)};
  const auto t = centripetal_parameters<2>(pts, false);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_NEAR(t[1], 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(t[2], 3.0 / 6.0, 1e-15);
  EXPECT_DOUBLE_EQ(t[3], 1.0);
  const auto closed = centripetal_parameters<2>(pts, true);
  EXPECT_EQ(closed.size(), 5u);
}

TEST(Interpolation, OpenCubicPassesThroughThePoints) {
  const std::vector<Vec3> pts = wobbly_loop(17);
  const NurbsCurve3 c = interpolate_cubic<3>(pts, false);
  EXPECT_EQ(c.degree(), 3);
  EXPECT_EQ(c.size(), 17);
  const auto t = centripetal_parameters<3>(pts, false);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_LE((c.evaluate(t[i]) - pts[i]).norm(), 1e-13);
}

TEST(Interpolation, ClosedCubicIsC2AcrossItsJoint) {
  const std::vector<Vec3> pts = wobbly_loop(11);
  const NurbsCurve3 c = interpolate_cubic<3>(pts, true);
  const auto t = centripetal_parameters<3>(pts, true);
  ASSERT_EQ(t.size(), pts.size() + 1);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_LE((c.evaluate(t[i]) - pts[i]).norm(), 1e-13);
  Vec3 a[3], b[3];
  c.derivatives(c.first_param(), 2, a);
  c.derivatives(c.last_param(), 2, b);
  for (int k = 0; k < 3; ++k) EXPECT_LE((a[k] - b[k]).norm(), 1e-10 * (1 + a[k].norm())) << "derivative " << k;
  // Interior knots are the parameters themselves (eq. 2-3 of the smooth-connection seed).
  for (std::size_t i = 1; i + 1 < t.size(); ++i) EXPECT_GE(multiplicity(c.knots(), t[i]), 1);
}

// Closed curves solve their collocation on the band closed into a ring (geom's collocation):
// 8 and 300 points with parameter steps that change by a factor of 50 round the loop; 5 and 6,
// too few for a ring of a band 7 wide, by the general sparse LU. Each passes through its points
// to rounding and closes C2.
TEST(Interpolation, ClosedCubicsOnUnevenParametersAndShortRingsPassThroughThePoints) {
  for (int n : {5, 6, 8, 300}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) {
      const double s = static_cast<double>(i) / n, angle = 2 * std::numbers::pi * s + 0.3 * std::sin(2 * std::numbers::pi * s);
      pts.emplace_back(std::cos(angle) * (1 + 0.2 * std::sin(3 * angle)), std::sin(angle), 0.1 * std::cos(5 * angle));
    }
    // Parameters stepping 0.02 over the first half of the loop and 1 over the rest.
    std::vector<double> t{0.0};
    for (int i = 1; i <= n; ++i) t.push_back(t.back() + (i < n / 2 ? 0.02 : 1.0));
    const NurbsCurve3 c = interpolate_cubic<3>(pts, true, t);
    for (int i = 0; i < n; ++i) {
      EXPECT_LE((c.evaluate(t[static_cast<std::size_t>(i)]) - pts[static_cast<std::size_t>(i)]).norm(), 1e-12) << n << " points, " << i;
    }
    Vec3 a[3], b[3];
    c.derivatives(c.first_param(), 2, a);
    c.derivatives(c.last_param(), 2, b);
    for (int k = 0; k < 3; ++k) EXPECT_LE((a[k] - b[k]).norm(), 1e-8 * (1 + a[k].norm())) << n << " points, derivative " << k;
  }
}

TEST(Interpolation, FewPointsLowerTheDegreeAndBadInputIsRefused) {
  const std::vector<Vec2> two{Vec2(0, 0), Vec2(1, 1)};
  const NurbsCurve2 line = interpolate_cubic<2>(two, false);
  EXPECT_EQ(line.degree(), 1);
  EXPECT_NEAR((line.evaluate(0.5) - Vec2(0.5, 0.5)).norm(), 0.0, 1e-15);
  const std::vector<Vec2> dup{Vec2(0, 0), Vec2(1, 1), Vec2(1, 1), Vec2(2, 0)};
  try {
    interpolate_cubic<2>(dup, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("points 1 and 2 coincide"), std::string::npos) << e.what();
  }
  EXPECT_THROW(interpolate_cubic<2>(two, true), Error);
}

TEST(Interpolation, GivenParametersAreWhereThePointsAre) {
  const std::vector<Vec3> pts = wobbly_loop(9);
  std::vector<double> t;
  for (int i = 0; i <= 9; ++i) t.push_back(2.0 + 0.5 * i + 0.05 * std::sin(i));
  for (bool closed : {false, true}) {
    const std::span<const double> at(t.data(), closed ? 10 : 9);
    const NurbsCurve3 c = interpolate_cubic<3>(pts, closed, at);
    EXPECT_DOUBLE_EQ(c.first_param(), t[0]);
    EXPECT_DOUBLE_EQ(c.last_param(), at.back());
    for (int i = 0; i < 9; ++i) EXPECT_LE((c.evaluate(t[static_cast<std::size_t>(i)]) - pts[static_cast<std::size_t>(i)]).norm(), 1e-12);
    if (closed) {
      EXPECT_LE((c.evaluate(at.back()) - pts[0]).norm(), 1e-12);
    }
  }
  const std::vector<double> bad{0.0, 1.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0};
  EXPECT_THROW(interpolate_cubic<3>(pts, false, bad), Error);
  EXPECT_THROW(interpolate_cubic<3>(pts, false, std::span<const double>(t.data(), 5)), Error);
}

}  // namespace
}  // namespace brep::geom
