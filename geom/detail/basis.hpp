#pragma once
// Internal: the basis-function algorithms (The NURBS Book, A2.2 and A2.3), written once. The
// template parameter FixedDegree >= 0 makes the degree a compile-time constant so that hot
// evaluators get unrolled loops; FixedDegree = -1 reads it at run time. Always inlined, so
// that the derivative order of the caller is a constant too.

#include <algorithm>
#include <utility>
#include <vector>

#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

inline constexpr int kRuntimeDegree = -1;

// The reciprocals 1 / (knots[k + r + 1] - knots[k + 1 - j + r]) that the basis recurrences
// of span k divide by (j = 1..p, r = 0..j-1, in that order): they depend on the span only,
// so an entity evaluated many times computes them once. Positive inside non-empty spans.
inline int reciprocals_per_span(int degree) { return degree * (degree + 1) / 2; }

inline void span_reciprocals(const double* knots, int span, int degree, double* out) {
  for (int j = 1; j <= degree; ++j) {
    for (int r = 0; r < j; ++r) *out++ = 1.0 / (knots[span + r + 1] - knots[span + 1 - j + r]);
  }
}

inline std::vector<double> reciprocal_knot_differences(const std::vector<double>& knots, int degree) {
  const int n = static_cast<int>(knots.size()) - degree - 1;
  const int per_span = reciprocals_per_span(degree);
  std::vector<double> out(static_cast<std::size_t>((n - degree) * per_span), 0.0);
  for (int k = degree; k < n; ++k) {
    if (knots[k] < knots[k + 1]) span_reciprocals(knots.data(), k, degree, out.data() + (k - degree) * per_span);
  }
  return out;
}

inline constexpr int kMaxReciprocalsPerSpan = kMaxDegree * (kMaxDegree + 1) / 2;

// `reciprocals`: the span's reciprocal knot differences (span_reciprocals).
template <int FixedDegree>
[[gnu::always_inline]] inline void basis_functions_impl(const double* knots, int span, int runtime_degree, double u, double* out,
                                 const double* reciprocals) {
  const int p = FixedDegree >= 0 ? FixedDegree : runtime_degree;
  double left[kMaxDegree + 1];
  double right[kMaxDegree + 1];
  out[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] * *reciprocals++;
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

// out[k * (p + 1) + j]: the k-th derivative of N_{span-p+j}, k = 0..order.
template <int FixedDegree>
[[gnu::always_inline]] inline void basis_derivatives_impl(const double* knots, int span, int runtime_degree, double u, int order,
                                   double* out, const double* reciprocals) {
  constexpr int kN = FixedDegree >= 0 ? FixedDegree + 1 : kMaxDegree + 1;
  const int p = FixedDegree >= 0 ? FixedDegree : runtime_degree;
  const int stride = p + 1;
  // ndu's upper triangle holds the basis functions of every degree up to p, its lower
  // triangle the reciprocals of the knot differences: each division happens once.
  double ndu[kN][kN];
  double left[kN];
  double right[kN];
  double a[2][kN] = {};
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = *reciprocals++;
      const double temp = ndu[r][j - 1] * ndu[j][r];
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
        a[s2][0] = a[s1][0] * ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) * ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] * ndu[pk + 1][r];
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

}  // namespace brep::geom::detail
