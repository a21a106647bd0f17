#include "geom/nurbs_curve.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/piece_samples.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

template <class F>
void expect_error(F&& f, ErrorCode code, const std::string& fragment) {
  try {
    f();
    FAIL() << "expected an error mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(NurbsCurve, RejectsBadInputWithTheRuleThatFailed) {
  const std::vector<double> k{0, 0, 0, 1, 1, 1};
  const std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  expect_error([&] { NurbsCurve3(2, k, pts, {1.0, 0.0, 1.0}); }, ErrorCode::kInvalidWeights, "weight 0 of control point 1");
  expect_error([&] { NurbsCurve3(2, k, pts, {1.0, -2.0, 1.0}); }, ErrorCode::kInvalidWeights, "control point 1");
  expect_error([&] { NurbsCurve3(2, k, pts, {1.0, std::nan(""), 1.0}); }, ErrorCode::kInvalidWeights, "not finite");
  expect_error([&] { NurbsCurve3(2, k, pts, {1.0, 1.0}); }, ErrorCode::kInvalidControlPoints, "2 weights for 3");
  expect_error([&] { NurbsCurve3(2, {0, 0, 0, 1, 1}, pts); }, ErrorCode::kInvalidKnots, "5 knots for 3 control points");
  expect_error([&] { NurbsCurve3(3, k, pts); }, ErrorCode::kInvalidKnots, "too few for degree 3");
  expect_error([&] { NurbsCurve3(2, k, {Vec3(0, 0, 0), Vec3(INFINITY, 0, 0), Vec3(1, 1, 0)}); },
               ErrorCode::kInvalidControlPoints, "control point 1 has a non-finite");
}

TEST(NurbsCurve, RationalCircleLiesOnTheCircle) {
  const Vec3 c(1.5, -2.0, 0.25);
  const Vec3 x = Vec3(1, 1, 0).normalized();
  const Vec3 y = Vec3(-1, 1, 1).normalized();
  const Vec3 z = x.cross(y);
  const double r = 3.7;
  const NurbsCurve3 circ = circle<3>(c, x, y, r);
  EXPECT_TRUE(circ.is_rational());
  EXPECT_DOUBLE_EQ(circ.first_param(), 0.0);
  EXPECT_DOUBLE_EQ(circ.last_param(), 2 * std::numbers::pi);
  for (int i = 0; i <= 10000; ++i) {
    const double u = circ.first_param() + (circ.last_param() - circ.first_param()) * i / 10000.0;
    Vec3 d[3];
    circ.derivatives(u, 2, d);
    EXPECT_NEAR(((d[0] - c).norm() - r) / r, 0.0, 1e-14);
    EXPECT_NEAR((d[0] - c).dot(z) / r, 0.0, 1e-14);
    // The tangent is perpendicular to the radius; the acceleration has no binormal part.
    EXPECT_NEAR((d[0] - c).dot(d[1]) / (r * d[1].norm()), 0.0, 1e-13);
    EXPECT_NEAR(d[2].dot(z) / d[2].norm(), 0.0, 1e-13);
  }
  // The parameter equals the angle at the knots.
  for (int q = 0; q <= 4; ++q) {
    const double a = q * 0.5 * std::numbers::pi;
    EXPECT_NEAR((circ.evaluate(a) - (c + r * (std::cos(a) * x + std::sin(a) * y))).norm(), 0.0, 1e-14 * r);
  }
}

TEST(NurbsCurve, TwoDimensionalArcs) {
  const NurbsCurve2 arc = circle_arc<2>(Vec2(0.5, 0.5), Vec2(1, 0), Vec2(0, 1), 0.25, 0.3, 2.9);
  for (int i = 0; i <= 1000; ++i) {
    const double u = 0.3 + 2.6 * i / 1000.0;
    EXPECT_NEAR((arc.evaluate(u) - Vec2(0.5, 0.5)).norm(), 0.25, 1e-15);
  }
  EXPECT_NEAR((arc.evaluate(0.3) - Vec2(0.5 + 0.25 * std::cos(0.3), 0.5 + 0.25 * std::sin(0.3))).norm(), 0, 1e-15);
  EXPECT_NEAR((arc.evaluate(2.9) - Vec2(0.5 + 0.25 * std::cos(2.9), 0.5 + 0.25 * std::sin(2.9))).norm(), 0, 1e-15);
}

TEST(NurbsCurve, DerivativesMatchFiniteDifferences) {
  test::Rng rng(3);
  for (int degree = 1; degree <= 5; ++degree) {
    const auto c = test::random_curve<3>(rng, degree, degree + 6, true);
    for (int s = 1; s < 50; ++s) {
      const double u = s / 50.0;
      Vec3 d[4];
      c.derivatives(u, 3, d);
      const double h = 1e-6;
      const Vec3 fd = (c.evaluate(u + h) - c.evaluate(u - h)) / (2 * h);
      // Knots may sit inside [u - h, u + h]; skip those samples.
      bool near_knot = false;
      for (double k : c.knots()) near_knot |= std::abs(k - u) < 2 * h;
      if (near_knot) continue;
      EXPECT_NEAR((d[1] - fd).norm(), 0.0, 1e-5 * (1 + d[1].norm()));
      EXPECT_NEAR((c.derivative(u, 2) - d[2]).norm(), 0.0, 1e-9 * (1 + d[2].norm()));
    }
  }
}

// Every piece sampled at the same local parameters by Bernstein weights gives the curve's own
// points and first derivatives, rational or not, with multiple knots (pieces of unequal span).
TEST(PieceSamples, MatchTheCurvesPointsAndDerivativesOnEveryPiece) {
  test::Rng rng(17);
  const std::vector<double> local{0.0, 0.125, 1.0 / 3.0, 0.5, 0.9, 1.0};
  for (int degree = 1; degree <= 5; ++degree) {
    for (bool rational : {false, true}) {
      const auto c = test::random_curve<2>(rng, degree, degree + 7, rational);
      const PieceSamples<2> samples(c, local);
      ASSERT_GE(samples.pieces(), 1);
      EXPECT_EQ(samples.first(0), c.first_param());
      EXPECT_EQ(samples.last(samples.pieces() - 1), c.last_param());
      for (int i = 0; i < samples.pieces(); ++i) {
        for (std::size_t k = 0; k < local.size(); ++k) {
          const double t = samples.first(i) + local[k] * (samples.last(i) - samples.first(i));
          Vec2 d[2];
          c.derivatives(t, 1, d);
          EXPECT_NEAR((samples.point(i, static_cast<int>(k)) - d[0]).norm(), 0.0, 1e-12) << degree << " " << rational << " piece " << i;
          // At an inner knot the curve's derivative is the next piece's (it may have a corner).
          if (local[k] == 1.0 && i + 1 < samples.pieces()) continue;
          EXPECT_NEAR((samples.derivative(i, static_cast<int>(k)) - d[1]).norm(), 0.0, 1e-10 * (1 + d[1].norm()))
              << degree << " " << rational << " piece " << i;
        }
      }
    }
  }
  EXPECT_THROW(PieceSamples<2>(test::random_curve<2>(rng, 3, 6, false), {0.5, 1.5}), Error);
}

TEST(NurbsCurve, PolynomialDerivativesAboveTheDegreeVanish) {
  test::Rng rng(11);
  const auto c = test::random_curve<2>(rng, 2, 5, false);
  EXPECT_FALSE(c.is_rational());
  std::vector<Vec2> d(12);
  c.derivatives(0.37, 11, d.data());
  for (int k = 3; k <= 11; ++k) EXPECT_EQ(d[static_cast<std::size_t>(k)].norm(), 0.0);
}

}  // namespace
}  // namespace brep::geom
