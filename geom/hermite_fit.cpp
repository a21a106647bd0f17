#include "geom/hermite_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace brep::geom {

namespace {

// Degree 7: the curves fitted are smooth between their breaks, and a Hermite fit of degree 7
// (C3, interpolating values and three derivatives) needs far fewer spans than a quintic.
constexpr int kDegree = 7;
// The most pieces a span that strays is cut into at once.
constexpr int kMostPieces = 6;
// Spans shorter than this (relative to [a, b]) are merged into their neighbours.
constexpr double kShortestSpan = 1e-6;

using Bezier = std::array<Vec2, kDegree + 1>;

// The Bezier over [a, a + h] with the values and first three derivatives ja, jb at its ends
// (Hermite interpolation of degree 7: the k-th derivative at an end fixes the k-th forward
// difference there).
Bezier hermite_bezier(const Jet2& ja, const Jet2& jb, double h) {
  Bezier p;
  p[0] = ja[0];
  p[1] = p[0] + h / 7.0 * ja[1];
  p[2] = 2.0 * p[1] - p[0] + h * h / 42.0 * ja[2];
  p[3] = 3.0 * p[2] - 3.0 * p[1] + p[0] + h * h * h / 210.0 * ja[3];
  p[7] = jb[0];
  p[6] = p[7] - h / 7.0 * jb[1];
  p[5] = 2.0 * p[6] - p[7] + h * h / 42.0 * jb[2];
  p[4] = 3.0 * p[5] - 3.0 * p[6] + p[7] - h * h * h / 210.0 * jb[3];
  return p;
}

Vec2 bezier_point(Bezier p, double s) {
  for (int r = kDegree; r > 0; --r) {
    for (int i = 0; i < r; ++i) p[i] = (1.0 - s) * p[i] + s * p[i + 1];
  }
  return p[0];
}

// How far the Hermite Bezier between two knots of the fit strays from f, as far as the
// checks see (beyond `tolerance` they stop): at the quarters, where its error (that of
// Hermite interpolation, ~ (s (1 - s))^4) is near its largest, and where the span reaches
// over knots of c (`knots`, sorted) at each of them and halfway between, so that no span of
// c goes unlooked at; the margin of two in the caller covers the rest. Infinite for NaNs.
double hermite_error(const JetCurve& f, double a, const Jet2& ja, double b, const Jet2& jb,
                     const std::vector<double>& knots, double tolerance) {
  const Bezier bezier = hermite_bezier(ja, jb, b - a);
  double worst = 0.0;
  const auto check = [&](double t) {
    const double e = (bezier_point(bezier, (t - a) / (b - a)) - f.value(t)).norm();
    worst = e <= worst ? worst : (std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
    return worst <= tolerance;
  };
  bool ok = true;
  for (double s : {0.25, 0.5, 0.75}) ok = check(a + s * (b - a)) && ok;
  if (!ok) return worst;
  double previous = a;
  for (auto k = std::upper_bound(knots.begin(), knots.end(), a); k != knots.end() && *k < b; ++k) {
    if (!check(*k) || !check(0.5 * (previous + *k))) return worst;
    previous = *k;
  }
  if (previous != a) check(0.5 * (previous + b));
  return worst;
}

// The B-spline of the Hermite Beziers between the knots x, span k from the jet right[k] at
// x[k] to left[k + 1] at x[k + 1]. Where the two jets at a knot agree the spans join C3 and
// the knot is fourfold (its middle control points are blossoms with the neighbouring knots,
// extended from either side); where they agree up to the second derivative, C2 (fivefold);
// elsewhere C0 (sevenfold, each span's own points).
NurbsCurve2 hermite_spline(const std::vector<double>& x, const std::vector<Jet2>& left, const std::vector<Jet2>& right) {
  const std::size_t n = x.size() - 1;
  std::vector<Bezier> spans;
  spans.reserve(n);
  for (std::size_t k = 0; k < n; ++k) spans.push_back(hermite_bezier(right[k], left[k + 1], x[k + 1] - x[k]));
  std::vector<double> knots;
  std::vector<Vec2> points;
  knots.reserve(2 * (kDegree + 1) + kDegree * (n - 1));
  points.reserve(8 + kDegree * (n - 1));
  knots.insert(knots.end(), kDegree + 1, x.front());
  points.insert(points.end(), spans.front().begin(), spans.front().begin() + 4);
  for (std::size_t k = 1; k < n; ++k) {
    const Bezier& l = spans[k - 1];
    const Bezier& r = spans[k];
    const double hl = x[k] - x[k - 1], hr = x[k + 1] - x[k];
    if (left[k] == right[k]) {
      points.insert(points.end(), {l[4], l[4] + (hl + hr) / hl * (l[5] - l[4]), r[2] - hl / hr * (r[3] - r[2]), r[3]});
      knots.insert(knots.end(), 4, x[k]);
    } else if (std::equal(left[k].begin(), left[k].begin() + 3, right[k].begin())) {
      points.insert(points.end(), {l[4], l[5], l[5] + (hl + hr) / hl * (l[6] - l[5]), r[2], r[3]});
      knots.insert(knots.end(), 5, x[k]);
    } else {
      points.insert(points.end(), {l[4], l[5], l[6], l[7], r[1], r[2], r[3]});
      knots.insert(knots.end(), kDegree, x[k]);
    }
  }
  points.insert(points.end(), spans.back().begin() + 4, spans.back().end());
  knots.insert(knots.end(), kDegree + 1, x.back());
  return NurbsCurve2(kDegree, std::move(knots), std::move(points));
}

// The pieces a Hermite span of `length` that strays by `error` (against `tolerance`) is cut
// into: Hermite interpolation's error shrinks with the 8th power of the span, so its error
// says how many, with a tenth to spare (halving alone overshoots by 40% on average); at most
// kMostPieces, and two where the error is far off that model (a hook) or the pieces would be
// shorter than `shortest`. 0 where the span is too short to cut.
int pieces_needed(double error, double tolerance, double length, double shortest) {
  if (!(length > 2.0 * shortest)) return 0;
  const double needed = std::isfinite(error) ? 1.1 * std::pow(error / tolerance, 1.0 / 8.0) : 2.0;
  if (needed > kMostPieces) return 2;
  return static_cast<int>(std::clamp(std::ceil(needed), 2.0, std::min(std::floor(length / shortest), double{kMostPieces})));
}

}  // namespace

std::optional<NurbsCurve2> hermite_fit(const JetCurve& f, double a, double b, const std::vector<double>& rough,
                                       const std::vector<double>& checks, double tolerance, int& spans) {
  // Knots a hair apart (or from the ends: a crossing next to a knot) would only make spans
  // too short to matter.
  const double shortest = kShortestSpan * (b - a);
  std::vector<double> breaks{a};
  for (double k : rough) {
    if (k - breaks.back() > shortest && b - k > shortest) breaks.push_back(k);
  }
  breaks.push_back(b);
  const std::vector<double>& knots = checks;
  // Room for the spans most fits need, so that the vectors rarely grow.
  constexpr std::size_t kUsualSpans = 16;
  std::vector<double> x{a};
  std::vector<Jet2> left{f.jet(a)}, right;
  x.reserve(kUsualSpans + 1);
  left.reserve(kUsualSpans + 1);
  right.reserve(kUsualSpans);
  std::vector<std::pair<double, Jet2>> pending;
  pending.reserve(2 * kMostPieces);
  Jet2 start = left.front();
  for (std::size_t s = 1; s < breaks.size(); ++s) {
    // An inner break is where the curve is C2 but not C3: the span before it ends with the
    // third derivative of its own side, the one after starts with the other's (a C2 join).
    const bool knot = s + 1 < breaks.size();
    const Jet2 after = f.jet(breaks[s]);
    Jet2 before = after;
    if (knot) {
      before = f.jet(std::nextafter(breaks[s], a));
      std::copy(after.begin(), after.begin() + 3, before.begin());
    }
    // The span from x.back() to the last pending end is fitted or cut, left to right.
    pending.assign(1, {breaks[s], before});
    while (!pending.empty()) {
      const double lo = x.back(), hi = pending.back().first;
      Jet2 from = start, to = pending.back().second;
      const double error = hermite_error(f, lo, from, hi, to, knots, 0.5 * tolerance);
      bool fits = error <= 0.5 * tolerance;
      const int pieces = fits ? 0 : pieces_needed(error, 0.5 * tolerance, hi - lo, shortest);
      if (!fits && pieces == 0) {
        const Vec2 slope = (to[0] - from[0]) / (hi - lo);
        from = {from[0], slope, Vec2::Zero(), Vec2::Zero()};
        to = {to[0], slope, Vec2::Zero(), Vec2::Zero()};
        if (!(hermite_error(f, lo, from, hi, to, knots, 0.5 * tolerance) <= 0.5 * tolerance)) return std::nullopt;
        fits = true;
      }
      if (fits) {
        if (--spans < 0) return std::nullopt;
        right.push_back(from);
        x.push_back(hi);
        left.push_back(to);
        start = pending.back().second;  // the curve's own jet, also after a chord
        pending.pop_back();
        continue;
      }
      for (int k = pieces - 1; k > 0; --k) {
        const double t = lo + (hi - lo) * k / pieces;
        pending.emplace_back(t, f.jet(t));
      }
    }
    if (knot) start = after;
  }
  return hermite_spline(x, left, right);
}

}  // namespace brep::geom
