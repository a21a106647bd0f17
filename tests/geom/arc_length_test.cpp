#include "geom/arc_length.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geom/circle.hpp"
#include "geom/gauss_legendre.hpp"

namespace brep::geom {
namespace {

TEST(ArcLength, CircleAndArcsHaveTheirClosedFormLengths) {
  const NurbsCurve3 c = circle<3>(Vec3(1, 2, 3), Vec3::UnitY(), Vec3::UnitZ(), 2.5);
  EXPECT_NEAR(arc_length(c), 2 * std::numbers::pi * 2.5, 1e-12);
  // Between knots the parameter is not the angle, but at knots it is.
  EXPECT_NEAR(arc_length(c, 0.0, 0.5 * std::numbers::pi), 0.5 * std::numbers::pi * 2.5, 1e-12);
  const NurbsCurve2 arc = circle_arc<2>(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), 1.0, 0.2, 1.7);
  EXPECT_NEAR(arc_length(arc), 1.5, 1e-12);
}

TEST(ArcLength, LineSegmentsAndCusps) {
  // A polyline of degree 1 with a corner, and a cubic with a cusp (coincident control points).
  const NurbsCurve2 poly(1, {0, 0, 0.5, 1, 1}, {Vec2(0, 0), Vec2(3, 4), Vec2(3, 0)});
  EXPECT_NEAR(arc_length(poly), 9.0, 1e-13);
  const NurbsCurve2 cusp(3, {0, 0, 0, 0, 1, 1, 1, 1}, {Vec2(0, 0), Vec2(1, 1), Vec2(0, 1), Vec2(1, 0)});
  // Against a fine polyline.
  double polyline = 0.0;
  for (int i = 0; i < 200000; ++i) polyline += (cusp.evaluate((i + 1) / 200000.0) - cusp.evaluate(i / 200000.0)).norm();
  EXPECT_NEAR(arc_length(cusp), polyline, 1e-8);
}

TEST(GaussLegendre, RulesIntegratePolynomialsExactly) {
  for (int n = 1; n <= 16; ++n) {
    const QuadratureRule rule = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weights[static_cast<std::size_t>(i)] * std::pow(rule.nodes[static_cast<std::size_t>(i)], k);
      EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-15) << "n " << n << " k " << k;
    }
  }
}

}  // namespace
}  // namespace brep::geom
