#include "geom/gauss_legendre.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::geom {

namespace {

constexpr int kMaxPoints = 16;

struct Rules {
  std::array<std::array<double, kMaxPoints>, kMaxPoints + 1> nodes{};
  std::array<std::array<double, kMaxPoints>, kMaxPoints + 1> weights{};
};

// P_n(x) and P_n'(x) by the three-term recurrence.
void legendre(int n, double x, double& p, double& dp) {
  double p0 = 1.0;
  double p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  p = n == 0 ? 1.0 : p1;
  dp = n * (x * p1 - p0) / (x * x - 1.0);
}

// Newton on the Legendre polynomial from Chebyshev-like starts: full double precision.
Rules make_rules() {
  Rules r;
  for (int n = 1; n <= kMaxPoints; ++n) {
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double p = 0.0;
      double dp = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        legendre(n, x, p, dp);
        const double dx = p / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      legendre(n, x, p, dp);
      r.nodes[n][i] = 0.5 * (1.0 - x);
      r.weights[n][i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved for [0, 1]
    }
  }
  return r;
}

const Rules& rules() {
  static const Rules r = make_rules();
  return r;
}

}  // namespace

QuadratureRule gauss_legendre(int n) {
  if (n < 1 || n > kMaxPoints) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("gauss_legendre: {} points outside [1, {}]", n, kMaxPoints));
  }
  const Rules& r = rules();
  return {std::span<const double>(r.nodes[n].data(), static_cast<std::size_t>(n)),
          std::span<const double>(r.weights[n].data(), static_cast<std::size_t>(n))};
}

}  // namespace brep::geom
