#include "geom/knot_vector.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"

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
  // upper_bound gives the first knot > u; its predecessor starts the span.
  const auto first = knots.begin() + degree;
  const auto last = knots.begin() + n + 1;
  return static_cast<int>(std::upper_bound(first, last, u) - knots.begin()) - 1;
}

void basis_functions(std::span<const double> knots, int span, int degree, double u, double* out) {
  double left[kMaxDegree + 1];
  double right[kMaxDegree + 1];
  out[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

// The NURBS Book, algorithm A2.3.
void basis_derivatives(std::span<const double> knots, int span, int degree, double u, int order,
                       double* out) {
  constexpr int kN = kMaxDegree + 1;
  const int p = degree;
  const int stride = p + 1;
  double ndu[kN][kN];
  double left[kN];
  double right[kN];
  double a[2][kN];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) out[j] = ndu[j][p];
  const int top = std::min(order, p);
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= top; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      out[k * stride + r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= top; ++k) {
    for (int j = 0; j <= p; ++j) out[k * stride + j] *= factor;
    factor *= p - k;
  }
  for (int k = top + 1; k <= order; ++k) {
    for (int j = 0; j <= p; ++j) out[k * stride + j] = 0.0;
  }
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
