#include "geom/adaptive_quadrature.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::geom {

namespace {

constexpr int kMaxComponents = 16;
using Values = std::array<double, kMaxComponents>;

// The 21-point Gauss-Kronrod rule on [-1, 1] (QUADPACK's qk21): the 10-point Gauss rule's
// nodes (odd entries) and ten more, so that one set of 21 values gives both the integral
// (exact for polynomials of degree 31) and, from the Gauss rule, an estimate of its error:
// 21 evaluations per accepted interval where comparing a rule with its two halves takes 48.
constexpr std::array<double, 11> kKronrodNodes{
    0.995657163025808080735527280689003, 0.973906528517171720077964012084452, 0.930157491355708226001207180059508,
    0.865063366688984510732096688423493, 0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
    0.562757134668604683339000099272694, 0.433395394129247190799265943165784, 0.294392862701460198131126603103866,
    0.148874338981631210884826001129720, 0.0};
constexpr std::array<double, 11> kKronrodWeights{
    0.011694638867371874278064396062192, 0.032558162307964727478818972459390, 0.054755896574351996031381300244580,
    0.075039674810919952767043140916190, 0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
    0.123491976262065851077958109831074, 0.134709217311473325928054001771707, 0.142775938577060080797094273138717,
    0.147739104901338491374841515972068, 0.149445554002916905664936468389821};
// Weights of the Gauss rule at kKronrodNodes[1], [3], ..., [9].
constexpr std::array<double, 5> kGaussWeights{0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
                                              0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
                                              0.295524224714752870173892994651338};

struct Estimate {
  Values value{};
  Values error{};
  Values magnitude{};  // the rule applied to |f|: the scale of rounding and of the tolerance
};

// QUADPACK's error estimate: the Kronrod-Gauss difference, made less pessimistic where it is
// already small against the integrand's variation on the interval (the Kronrod value is
// far more accurate than the Gauss value the difference measures).
double kronrod_error(double difference, double variation) {
  if (variation == 0.0 || difference == 0.0) return std::abs(difference);
  return variation * std::min(1.0, std::pow(200.0 * std::abs(difference) / variation, 1.5));
}

Estimate kronrod(const std::function<void(double, double*)>& f, int count, double a, double b) {
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  std::array<Values, 21> samples{};
  for (std::size_t i = 0; i < kKronrodNodes.size(); ++i) {
    f(centre - half * kKronrodNodes[i], samples[i].data());
    if (i + 1 < kKronrodNodes.size()) f(centre + half * kKronrodNodes[i], samples[20 - i].data());
  }
  Estimate e;
  for (int c = 0; c < count; ++c) {
    const auto k = static_cast<std::size_t>(c);
    double sum = kKronrodWeights[10] * samples[10][k], gauss = 0.0, absolute = kKronrodWeights[10] * std::abs(samples[10][k]);
    for (std::size_t i = 0; i < 10; ++i) {
      const double pair = samples[i][k] + samples[20 - i][k];
      sum += kKronrodWeights[i] * pair;
      absolute += kKronrodWeights[i] * (std::abs(samples[i][k]) + std::abs(samples[20 - i][k]));
      if (i % 2 == 1) gauss += kGaussWeights[i / 2] * pair;
    }
    const double mean = 0.5 * sum;
    double variation = kKronrodWeights[10] * std::abs(samples[10][k] - mean);
    for (std::size_t i = 0; i < 10; ++i) {
      variation += kKronrodWeights[i] * (std::abs(samples[i][k] - mean) + std::abs(samples[20 - i][k] - mean));
    }
    e.value[k] = sum * half;
    e.magnitude[k] = absolute * std::abs(half);
    e.error[k] = kronrod_error((sum - gauss) * half, variation * std::abs(half));
  }
  return e;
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
  // Below some hundreds of ulps of the magnitude no bisection can help: rounding in the
  // integrand (high-degree rational evaluation loses that much) limits there.
  constexpr double kRoundingUlps = 1024.0;
  const double floor = kRoundingUlps * std::numeric_limits<double>::epsilon() * largest(whole.magnitude, count);
  if (depth <= 0 || budget <= 0 || largest(whole.error, count) <= std::max(tol, floor)) return whole.value;
  --budget;
  const double m = 0.5 * (a + b);
  const Estimate left = kronrod(f, count, a, m), right = kronrod(f, count, m, b);
  return add(adaptive(f, count, a, m, left, 0.5 * tol, depth - 1, budget),
             adaptive(f, count, m, b, right, 0.5 * tol, depth - 1, budget), count);
}

}  // namespace

void integrate(const std::function<void(double, double*)>& f, int count, double a, double b, double* out,
               const QuadratureOptions& options) {
  if (count < 1 || count > kMaxComponents) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("integrate: {} components outside [1, {}]", count, kMaxComponents));
  }
  const Estimate whole = kronrod(f, count, a, b);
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
