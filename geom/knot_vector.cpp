#include "geom/knot_vector.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/basis.hpp"

namespace brep::geom {

namespace {

[[noreturn]] void fail(std::string_view what, const std::string& rule) {
  throw Error(ErrorCode::kInvalidKnots, fmt::format("{}: {}", what, rule));
}

}  // namespace

void validate_knots(std::span<const double> knots, int degree, std::size_t control_points,
                    bool require_clamped, std::string_view what) {
  if (degree < 1 || degree > kMaxDegree) {
    fail(what, fmt::format("degree {} is outside [1, {}]", degree, kMaxDegree));
  }
  const std::size_t p = static_cast<std::size_t>(degree);
  if (control_points < p + 1) {
    fail(what, fmt::format("{} control points are too few for degree {} (need at least {})",
                           control_points, degree, p + 1));
  }
  if (knots.size() != control_points + p + 1) {
    fail(what, fmt::format("{} knots for {} control points of degree {}: need n + p + 1 = {}",
                           knots.size(), control_points, degree, control_points + p + 1));
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) fail(what, fmt::format("knot {} is not finite", i));
    if (i > 0 && knots[i] < knots[i - 1]) {
      fail(what, fmt::format("knots decrease at index {} ({} after {})", i, knots[i], knots[i - 1]));
    }
  }
  for (std::size_t i = 0; i < knots.size();) {
    std::size_t j = i;
    while (j < knots.size() && knots[j] == knots[i]) ++j;
    if (j - i > p + 1) {
      fail(what, fmt::format("knot {} has multiplicity {} > degree + 1 = {}", knots[i], j - i, p + 1));
    }
    i = j;
  }
  if (!(knots[p] < knots[control_points])) {
    fail(what, fmt::format("empty parametric domain [{}, {}]", knots[p], knots[control_points]));
  }
  if (require_clamped && !is_clamped(knots, degree)) {
    fail(what, "not clamped: the first and last p + 1 knots must be equal "
               "(convert unclamped or periodic input with clamp_curve / clamp_surface)");
  }
}

int find_span(std::span<const double> knots, int degree, double u) {
  const int n = static_cast<int>(knots.size()) - degree - 1;  // number of control points
  if (u >= knots[n]) {
    int k = n - 1;
    while (k > degree && knots[k] == knots[k + 1]) --k;
    return k;
  }
  if (u <= knots[degree]) {
    int k = degree;
    while (k < n - 1 && knots[k] == knots[k + 1]) ++k;
    return k;
  }
  // Interpolation search: guess the span from u's place in the domain, which is exact for
  // uniform knots and a step or two off for most others, so that neither scattered nor
  // coherent evaluation pays for a bisection; clustered knots fall back to one.
  const double a = knots[degree];
  const double b = knots[n];
  int k = degree + static_cast<int>((u - a) / (b - a) * (n - degree));
  k = std::clamp(k, degree, n - 1);
  constexpr int kLocalSteps = 3;
  for (int step = 0; step < kLocalSteps; ++step) {
    if (knots[k] > u) {
      --k;
    } else if (knots[k + 1] <= u) {
      ++k;
    } else {
      return k;
    }
  }
  // The last knot <= u in [knots[p], knots[n]], by a branch-free bisection.
  const double* base = knots.data() + degree;
  int length = n - degree + 1;
  while (length > 1) {
    const int half = length / 2;
    base = base[half] <= u ? base + half : base;
    length -= half;
  }
  return static_cast<int>(base - knots.data());
}

void basis_functions(std::span<const double> knots, int span, int degree, double u, double* out) {
  double reciprocals[detail::kMaxReciprocalsPerSpan];
  detail::span_reciprocals(knots.data(), span, degree, reciprocals);
  detail::basis_functions_impl<detail::kRuntimeDegree>(knots.data(), span, degree, u, out, reciprocals);
}

void basis_derivatives(std::span<const double> knots, int span, int degree, double u, int order, double* out) {
  double reciprocals[detail::kMaxReciprocalsPerSpan];
  detail::span_reciprocals(knots.data(), span, degree, reciprocals);
  detail::basis_derivatives_impl<detail::kRuntimeDegree>(knots.data(), span, degree, u, order, out, reciprocals);
}

int multiplicity(std::span<const double> knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

std::vector<double> interior_breaks(std::span<const double> knots, int degree) {
  const std::size_t n = knots.size() - static_cast<std::size_t>(degree) - 1;
  const double a = knots[static_cast<std::size_t>(degree)];
  const double b = knots[n];
  std::vector<double> out;
  for (double k : knots) {
    if (k > a && k < b && (out.empty() || out.back() != k)) out.push_back(k);
  }
  return out;
}

bool is_clamped(std::span<const double> knots, int degree) {
  const std::size_t p = static_cast<std::size_t>(degree);
  if (knots.size() < 2 * p + 2) return false;
  for (std::size_t i = 1; i <= p; ++i) {
    if (knots[i] != knots[0] || knots[knots.size() - 1 - i] != knots.back()) return false;
  }
  return true;
}

}  // namespace brep::geom
