#include "geom/fitting.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

TEST(Fitting, ReportedDeviationIsTheTrueOneAndShrinksWithMoreControlPoints) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 400; ++i) {
    const double x = i / 400.0;
    pts.emplace_back(x, std::exp(-3 * x) * std::sin(8 * x));
  }
  double previous = INFINITY;
  double before_previous = INFINITY;
  for (int n : {10, 20, 40, 80}) {
    const CurveFit<2> fit = fit_least_squares<2>(pts, 3, n);
    EXPECT_EQ(fit.curve.size(), n);
    EXPECT_EQ((fit.curve.evaluate(fit.curve.first_param()) - pts.front()).norm(), 0.0);
    EXPECT_LE((fit.curve.evaluate(fit.curve.last_param()) - pts.back()).norm(), 1e-15);
    EXPECT_LT(fit.max_deviation, previous);
    before_previous = previous;
    previous = fit.max_deviation;
    // The reported deviation is the largest distance to a dense sampling of the curve.
    double worst = 0.0;
    for (const Vec2& p : pts) {
      double nearest = INFINITY;
      for (int s = 0; s <= 40000; ++s) nearest = std::min(nearest, (fit.curve.evaluate(s / 40000.0) - p).norm());
      worst = std::max(worst, nearest);
    }
    // Sampling overestimates the true distance slightly, never underestimates it.
    EXPECT_LE(fit.max_deviation, worst + 1e-15);
    EXPECT_GE(fit.max_deviation, worst - 2e-6);
  }
  // Cubic splines converge like h^4: doubling the control points gains far more than 8x.
  EXPECT_GT(before_previous / previous, 8.0);
  EXPECT_LT(previous, 1e-4);
}

TEST(Fitting, ExactWhenTheDataLieInTheSpace) {
  // Points on a parabola, fitted by quadratics: the fit reproduces it.
  std::vector<Vec3> pts;
  std::vector<double> t;
  for (int i = 0; i <= 50; ++i) {
    const double x = i / 50.0;
    pts.emplace_back(x, x * x, 1 - x);
    t.push_back(x);
  }
  const CurveFit<3> fit = fit_least_squares<3>(pts, 2, 5, t);
  EXPECT_LT(fit.max_deviation, 1e-14);
}

TEST(Fitting, RefusesUnderdeterminedInput) {
  const std::vector<Vec2> pts{Vec2(0, 0), Vec2(1, 0), Vec2(2, 1)};
  EXPECT_THROW(fit_least_squares<2>(pts, 3, 5), Error);
  const std::vector<double> bad{0.0, 0.5, 0.5};
  EXPECT_THROW(fit_least_squares<2>(pts, 1, 2, bad), Error);
}

// The banded solve on given knots: data sampled from a spline on those knots give it back
// (its control points to rounding), and a gap in the data is refused, not papered over.
TEST(Fitting, OnGivenKnotsASplinesOwnSamplesGiveItBack) {
  test::Rng rng(11);
  for (int degree : {3, 5, 9}) {
    const NurbsCurve2 c = test::random_curve<2>(rng, degree, degree + 12, false, 2);
    std::vector<double> t;
    std::vector<Vec2> p;
    for (int i = 0; i <= 400; ++i) {
      t.push_back(c.first_param() + (c.last_param() - c.first_param()) * i / 400.0);
      p.push_back(c.evaluate(t.back()));
    }
    const NurbsCurve2 fit = least_squares_on_knots<2>(p, degree, c.knots(), t);
    for (int i = 0; i < c.size(); ++i) {
      EXPECT_LT((fit.control_point(i) - c.control_point(i)).norm(), 1e-9) << "degree " << degree << " point " << i;
    }
  }
  std::vector<double> uniform = {0, 0, 0, 0};
  for (int k = 1; k <= 8; ++k) uniform.push_back(k / 9.0);
  uniform.insert(uniform.end(), {1, 1, 1, 1});
  std::vector<Vec2> net;
  for (int i = 0; i < 12; ++i) net.emplace_back(i, (i * 7) % 5);
  const NurbsCurve2 c(3, uniform, net);  // basis function 4 lives on [4/9, 8/9] alone
  std::vector<double> t;
  std::vector<Vec2> p;
  for (int i = 0; i <= 40; ++i) {
    const double x = c.first_param() + (c.last_param() - c.first_param()) * i / 40.0;
    if (x > 0.4 && x < 0.9) continue;  // spans there hold no data
    t.push_back(x);
    p.push_back(c.evaluate(x));
  }
  EXPECT_THROW(least_squares_on_knots<2>(p, 3, c.knots(), t), Error);
}

}  // namespace
}  // namespace brep::geom
