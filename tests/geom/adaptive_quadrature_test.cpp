// The adaptive integrator behind arc lengths, loop areas and mass properties.

#include <cmath>

#include <gtest/gtest.h>

#include "geom/adaptive_quadrature.hpp"

namespace brep::geom {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(AdaptiveQuadrature, PolynomialsOfDegreeNineteenInTwentyOneEvaluations) {
  int calls = 0;
  const double v = integrate(
      [&](double x) {
        ++calls;
        return std::pow(x, 19) - 3 * std::pow(x, 7) + 2;
      },
      -1.0, 2.0);
  EXPECT_NEAR(v, (std::pow(2.0, 20) - 1) / 20 - 3 * (std::pow(2.0, 8) - 1) / 8 + 6, 1e-9);
  EXPECT_EQ(calls, 21);
}

TEST(AdaptiveQuadrature, PolynomialsOfDegreeThirtyOneExactly) {
  const double v = integrate([](double x) { return std::pow(x, 31); }, 0.0, 1.0);
  EXPECT_NEAR(v, 1.0 / 32, 1e-15);
}

TEST(AdaptiveQuadrature, SmoothRationalFunctionsToRoundingAndCheaply) {
  int calls = 0;
  const double v = integrate(
      [&](double x) {
        ++calls;
        return 1.0 / (1.0 + x * x);
      },
      0.0, 1.0);
  EXPECT_NEAR(v, kPi / 4, 1e-15);
  EXPECT_LE(calls, 3 * 21);
}

TEST(AdaptiveQuadrature, KinksAndSquareRootEndsAreBisectedDown) {
  EXPECT_NEAR(integrate([](double x) { return std::abs(x - 0.3); }, 0.0, 1.0), 0.5 * (0.09 + 0.49), 1e-13);
  EXPECT_NEAR(integrate([](double x) { return std::sqrt(x); }, 0.0, 1.0), 2.0 / 3.0, 1e-12);
}

TEST(AdaptiveQuadrature, SeveralComponentsJudgedByTheLargestError) {
  double out[2];
  integrate(
      [](double x, double* y) {
        y[0] = std::cos(x);
        y[1] = std::exp(x);
      },
      2, 0.0, kPi, out);
  EXPECT_NEAR(out[0], 0.0, 1e-14);
  EXPECT_NEAR(out[1], std::exp(kPi) - 1, 1e-12);
}

TEST(AdaptiveQuadrature, TheBisectionBudgetBoundsTheWork) {
  int calls = 0;
  QuadratureOptions options;
  options.max_bisections = 10;
  // Not integrable to any tolerance: the budget, not the accuracy, ends it.
  integrate(
      [&](double x) {
        ++calls;
        return std::sin(1.0 / (x + 1e-9));
      },
      0.0, 1.0, options);
  EXPECT_LE(calls, 21 * (1 + 2 * 10));
}

TEST(AdaptiveQuadrature, ComponentCountsOutsideTheRangeAreRefused) {
  double out[1];
  EXPECT_ANY_THROW(integrate([](double, double*) {}, 0, 0.0, 1.0, out));
  EXPECT_ANY_THROW(integrate([](double, double*) {}, 17, 0.0, 1.0, out));
}

}  // namespace
}  // namespace brep::geom
