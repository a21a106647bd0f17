#pragma once
// Internal: the B-spline algorithms written once, over any Eigen column-vector point type.
// Curves use homogeneous points (w*x, w*y[, w*z], w); surfaces run the same code on whole
// rows of their control net (one "point" = one row of homogeneous points, an Eigen::VectorXd),
// so that each piece of math has a single implementation. Include from .cpp files only.

#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

template <class P>
struct Spline {
  int degree = 0;
  std::vector<double> knots;
  std::vector<P> points;

  int size() const { return static_cast<int>(points.size()); }
  double first() const { return knots[static_cast<std::size_t>(degree)]; }
  double last() const { return knots[points.size()]; }
};

// Value of the spline at u (on the homogeneous points: no division).
template <class P>
P evaluate(const Spline<P>& s, double u) {
  double basis[kMaxDegree + 1];
  const int span = find_span(s.knots, s.degree, u);
  basis_functions(s.knots, span, s.degree, u, basis);
  P out = basis[0] * s.points[static_cast<std::size_t>(span - s.degree)];
  for (int j = 1; j <= s.degree; ++j) {
    out += basis[j] * s.points[static_cast<std::size_t>(span - s.degree + j)];
  }
  return out;
}

// Inserts u `times` times (The NURBS Book, A5.1). The caller keeps the multiplicity of u at
// most the degree; inserting at the domain ends of an unclamped vector is allowed.
template <class P>
void insert_knot(Spline<P>& s, double u, int times) {
  if (times <= 0) return;
  const int p = s.degree;
  const int mult = multiplicity(s.knots, u);
  assert(mult + times <= p);
  // Span k with knots[k] <= u < knots[k + 1], counted over the whole knot vector.
  const int k = static_cast<int>(std::upper_bound(s.knots.begin(), s.knots.end(), u) - s.knots.begin()) - 1;
  const int np = s.size() - 1;
  const int r = times;
  const auto& up = s.knots;
  const auto& pw = s.points;

  std::vector<double> uq(up.size() + static_cast<std::size_t>(r));
  for (int i = 0; i <= k; ++i) uq[i] = up[i];
  for (int i = 1; i <= r; ++i) uq[k + i] = u;
  for (int i = k + 1; i < static_cast<int>(up.size()); ++i) uq[i + r] = up[i];

  std::vector<P> qw(pw.size() + static_cast<std::size_t>(r), pw[0]);
  for (int i = 0; i <= k - p; ++i) qw[i] = pw[i];
  for (int i = k - mult; i <= np; ++i) qw[i + r] = pw[i];
  std::vector<P> rw;
  rw.reserve(static_cast<std::size_t>(p - mult + 1));
  for (int i = 0; i <= p - mult; ++i) rw.push_back(pw[k - p + i]);
  int l = k - p;
  for (int j = 1; j <= r; ++j) {
    l = k - p + j;
    for (int i = 0; i <= p - j - mult; ++i) {
      const double alpha = (u - up[l + i]) / (up[i + k + 1] - up[l + i]);
      rw[i] = alpha * rw[i + 1] + (1.0 - alpha) * rw[i];
    }
    qw[l] = rw[0];
    qw[k + r - j - mult] = rw[p - j - mult];
  }
  for (int i = l + 1; i < k - mult; ++i) qw[i] = rw[i - l];
  s.knots = std::move(uq);
  s.points = std::move(qw);
}

// Raises the multiplicity of u to at least `target` (never above the degree).
template <class P>
void raise_multiplicity(Spline<P>& s, double u, int target) {
  const int have = multiplicity(s.knots, u);
  const int want = std::min(target, s.degree);
  if (have < want) insert_knot(s, u, want - have);
}

// The part of a clamped spline on [u, last] and [first, u]; u strictly inside the domain.
template <class P>
std::pair<Spline<P>, Spline<P>> split(Spline<P> s, double u) {
  raise_multiplicity(s, u, s.degree);
  const int p = s.degree;
  const auto below = static_cast<std::size_t>(std::lower_bound(s.knots.begin(), s.knots.end(), u) - s.knots.begin());
  const auto above = static_cast<std::size_t>(s.knots.end() - std::upper_bound(s.knots.begin(), s.knots.end(), u));
  Spline<P> left{p, {}, {}};
  left.knots.assign(s.knots.begin(), s.knots.begin() + static_cast<std::ptrdiff_t>(below));
  left.knots.insert(left.knots.end(), static_cast<std::size_t>(p + 1), u);
  left.points.assign(s.points.begin(), s.points.begin() + static_cast<std::ptrdiff_t>(below));
  Spline<P> right{p, std::vector<double>(static_cast<std::size_t>(p + 1), u), {}};
  right.knots.insert(right.knots.end(), s.knots.end() - static_cast<std::ptrdiff_t>(above), s.knots.end());
  right.points.assign(s.points.end() - static_cast<std::ptrdiff_t>(above), s.points.end());
  return {std::move(left), std::move(right)};
}

// Calls f(a, b, points) for each Bezier segment of the clamped spline (degree p, knots U,
// points pw), in order: its nonempty knot span [a, b] and its p + 1 points. The NURBS Book,
// A5.6: each span's missing knots inserted locally, O(n p^2) in all (inserting them one by one
// into the whole curve would be O(n^2 p)).
template <class P, class F>
void for_each_bezier_segment(int p, const std::vector<double>& U, const std::vector<P>& pw, F&& f) {
  const int m = static_cast<int>(U.size()) - 1;
  std::vector<P> q(pw.begin(), pw.begin() + (p + 1)), next(static_cast<std::size_t>(p + 1), pw[0]);
  std::vector<double> alphas(static_cast<std::size_t>(p + 1));
  int a = p, b = p + 1;
  while (b < m) {
    const int i = b;
    while (b < m && U[static_cast<std::size_t>(b + 1)] == U[static_cast<std::size_t>(b)]) ++b;
    const int mult = b - i + 1;
    const double lo = U[static_cast<std::size_t>(a)], hi = U[static_cast<std::size_t>(b)];
    if (mult < p) {
      const double numer = hi - lo;
      for (int j = p; j > mult; --j) {
        alphas[static_cast<std::size_t>(j - mult - 1)] = numer / (U[static_cast<std::size_t>(a + j)] - lo);
      }
      const int r = p - mult;
      for (int j = 1; j <= r; ++j) {
        const int save = r - j, start = mult + j;
        for (int k = p; k >= start; --k) {
          const double alpha = alphas[static_cast<std::size_t>(k - start)];
          q[static_cast<std::size_t>(k)] = alpha * q[static_cast<std::size_t>(k)] + (1.0 - alpha) * q[static_cast<std::size_t>(k - 1)];
        }
        if (b < m) next[static_cast<std::size_t>(save)] = q[static_cast<std::size_t>(p)];
      }
    }
    if (hi > lo) f(lo, hi, q);
    if (b < m) {
      // A knot of multiplicity p + 1 inside the domain (the curve is cut there) leaves nothing
      // of the last segment to carry over (found by fuzz/nurbs_fuzz).
      for (int k = std::max(0, p - mult); k <= p; ++k) next[static_cast<std::size_t>(k)] = pw[static_cast<std::size_t>(b - p + k)];
      q = next;
      a = b;
      ++b;
    }
  }
}

// The Bezier segments of a clamped spline, in order, each with knots [a]*(p+1) + [b]*(p+1).
template <class P>
std::vector<Spline<P>> bezier_segments(const Spline<P>& s) {
  const int p = s.degree;
  std::vector<Spline<P>> out;
  for_each_bezier_segment(p, s.knots, s.points, [&](double lo, double hi, const std::vector<P>& q) {
    Spline<P> seg{p, {}, q};
    seg.knots.insert(seg.knots.end(), static_cast<std::size_t>(p + 1), lo);
    seg.knots.insert(seg.knots.end(), static_cast<std::size_t>(p + 1), hi);
    out.push_back(std::move(seg));
  });
  return out;
}

// Reverses the direction of parametrisation: u -> first + last - u.
template <class P>
void reverse(Spline<P>& s) {
  const double sum = s.first() + s.last();
  std::reverse(s.points.begin(), s.points.end());
  std::reverse(s.knots.begin(), s.knots.end());
  for (double& k : s.knots) k = sum - k;
}

// Maps the domain affinely onto [a, b] (a < b); the shape is unchanged.
template <class P>
void reparametrize(Spline<P>& s, double a, double b) {
  const double f = s.first(), l = s.last();
  const double scale = (b - a) / (l - f);
  // The domain's ends map exactly (clamped ends stay clamped) and rounding never makes the
  // knots decrease: knots outside the domain (unclamped ends) map freely, those inside stay in [a, b].
  double previous = -std::numeric_limits<double>::infinity();
  for (double& k : s.knots) {
    const bool inside = k >= f && k <= l;
    k = k == f ? a : k == l ? b : a + (k - f) * scale;
    if (inside) k = std::clamp(k, a, b);
    k = std::max(k, previous);
    previous = k;
  }
}

// Makes the start of the knot vector clamped at the domain start without changing the
// curve on its domain: u = knots[p] raised to multiplicity p, then what lies before dropped.
template <class P>
void clamp_start(Spline<P>& s) {
  const int p = s.degree;
  const double a = s.first();
  raise_multiplicity(s, a, p);
  const auto below = static_cast<std::ptrdiff_t>(std::lower_bound(s.knots.begin(), s.knots.end(), a) - s.knots.begin());
  // After insertion a occupies [below, below + mult); the clamped vector keeps p + 1 copies.
  const int mult = multiplicity(s.knots, a);
  const std::ptrdiff_t first_kept_knot = below + mult - (p + 1);
  // Control points before index first_kept_knot belong to spans that end before a.
  s.knots.erase(s.knots.begin(), s.knots.begin() + first_kept_knot);
  s.points.erase(s.points.begin(), s.points.begin() + first_kept_knot);
  s.knots[0] = a;  // the first knot never influences the curve on its domain
}

// The same at the domain end: u = knots[n] raised to multiplicity p, what lies after dropped.
template <class P>
void clamp_end(Spline<P>& s) {
  const int p = s.degree;
  const double b = s.last();
  raise_multiplicity(s, b, p);
  const auto first_b = static_cast<std::size_t>(std::lower_bound(s.knots.begin(), s.knots.end(), b) - s.knots.begin());
  s.knots.resize(first_b + static_cast<std::size_t>(p) + 1);
  s.points.resize(first_b);
  s.knots.back() = b;
}

template <class P>
void clamp(Spline<P>& s) {
  clamp_start(s);
  clamp_end(s);
}

// The knots t_0 <= ... <= t_n of one period extended by p periodic copies on each side:
// the knot vector of the unclamped form of a periodic spline with n poles.
inline std::vector<double> periodic_knot_vector(int degree, const std::vector<double>& t) {
  const int n = static_cast<int>(t.size()) - 1;
  const double period = t.back() - t.front();
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(n + 2 * degree + 1));
  for (int j = -degree; j <= n + degree; ++j) {
    if (j < 0) {
      knots.push_back(t[static_cast<std::size_t>(j + n)] - period);
    } else if (j > n) {
      knots.push_back(t[static_cast<std::size_t>(j - n)] + period);
    } else {
      knots.push_back(t[static_cast<std::size_t>(j)]);
    }
  }
  return knots;
}

// Rows of a matrix <-> points, for the linear solves that several algorithms share.
template <class P>
Eigen::MatrixXd to_rows(const std::vector<P>& points) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(points.size()), points.empty() ? 0 : points[0].size());
  for (std::size_t i = 0; i < points.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return m;
}

template <class P>
std::vector<P> from_rows(const Eigen::MatrixXd& m) {
  std::vector<P> out(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) out[static_cast<std::size_t>(i)] = m.row(i).transpose();
  return out;
}

}  // namespace brep::geom::detail
