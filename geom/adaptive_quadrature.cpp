#include "geom/adaptive_quadrature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/gauss_legendre.hpp"

namespace brep::geom {

namespace {

constexpr int kMaxComponents = 16;
using Values = std::array<double, kMaxComponents>;

struct Estimate {
  Values value{};
  Values magnitude{};  // the same rule applied to |f|: the scale of rounding and of the tolerance
};

Estimate gauss(const std::function<void(double, double*)>& f, int count, double a, double b) {
  const QuadratureRule rule = gauss_legendre(16);
  Estimate e;
  double value[kMaxComponents];
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    f(a + (b - a) * rule.nodes[i], value);
    for (int c = 0; c < count; ++c) {
      e.value[static_cast<std::size_t>(c)] += rule.weights[i] * value[c];
      e.magnitude[static_cast<std::size_t>(c)] += rule.weights[i] * std::abs(value[c]);
    }
  }
  for (int c = 0; c < count; ++c) {
    e.value[static_cast<std::size_t>(c)] *= (b - a);
    e.magnitude[static_cast<std::size_t>(c)] *= std::abs(b - a);
  }
  return e;
}

double largest_difference(const Values& x, const Values& y, int count) {
  double worst = 0.0;
  for (int c = 0; c < count; ++c) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(c)] - y[static_cast<std::size_t>(c)]));
  return worst;
}

double largest(const Values& x, int count) {
  double worst = 0.0;
  for (int c = 0; c < count; ++c) worst = std::max(worst, std::abs(x[static_cast<std::size_t>(c)]));
  return worst;
}

Values add(const Values& x, const Values& y, int count) {
  Values out{};
  for (int c = 0; c < count; ++c) out[static_cast<std::size_t>(c)] = x[static_cast<std::size_t>(c)] + y[static_cast<std::size_t>(c)];
  return out;
}

// The tolerance is absolute (the caller scales it by the integral of |f|, as QUADPACK does),
// so that integrands whose parts cancel do not ask for digits that rounding already took.
Values adaptive(const std::function<void(double, double*)>& f, int count, double a, double b, const Estimate& whole,
                double tol, int depth, int& budget) {
  const double m = 0.5 * (a + b);
  const Estimate left = gauss(f, count, a, m);
  const Estimate right = gauss(f, count, m, b);
  const Values sum = add(left.value, right.value, count);
  // Below some hundreds of ulps of the magnitude no bisection can help: rounding in the
  // integrand (high-degree rational evaluation loses that much) limits there.
  constexpr double kRoundingUlps = 1024.0;
  const double floor =
      kRoundingUlps * std::numeric_limits<double>::epsilon() * largest(add(left.magnitude, right.magnitude, count), count);
  if (depth <= 0 || budget <= 0 || largest_difference(sum, whole.value, count) <= std::max(tol, floor)) return sum;
  --budget;
  return add(adaptive(f, count, a, m, left, 0.5 * tol, depth - 1, budget),
             adaptive(f, count, m, b, right, 0.5 * tol, depth - 1, budget), count);
}

}  // namespace

void integrate(const std::function<void(double, double*)>& f, int count, double a, double b, double* out,
               const QuadratureOptions& options) {
  if (count < 1 || count > kMaxComponents) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("integrate: {} components outside [1, {}]", count, kMaxComponents));
  }
  const Estimate whole = gauss(f, count, a, b);
  const double tol = std::max(options.absolute_tolerance, options.relative_tolerance * largest(whole.magnitude, count));
  int budget = options.max_bisections;
  const Values result = adaptive(f, count, a, b, whole, tol, options.max_depth, budget);
  for (int c = 0; c < count; ++c) out[c] = result[static_cast<std::size_t>(c)];
}

double integrate(const std::function<double(double)>& f, double a, double b, const QuadratureOptions& options) {
  double out = 0.0;
  integrate([&](double x, double* v) { v[0] = f(x); }, 1, a, b, &out, options);
  return out;
}

}  // namespace brep::geom
