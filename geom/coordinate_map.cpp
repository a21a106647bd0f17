#include "geom/coordinate_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/joining.hpp"
#include "geom/knot_vector.hpp"
#include "geom/line_segment.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

std::array<double, 4> CoordinateMap::jet(double x, double inside) const {
  if (!arc_) return {x, 1.0, 0.0, 0.0};
  return unit_arc_parameter_jet(start_, end_, x, inside);
}

CoordinateMap CoordinateMap::arc(double start, double end) {
  CoordinateMap map;
  map.arc_ = true;
  map.start_ = start;
  map.end_ = end;
  const UnitArc pieces = unit_arc(start, end);
  map.breaks_ = interior_breaks(pieces.knots, 2);
  return map;
}

double CoordinateMap::operator()(double x) const { return arc_ ? unit_arc_parameter(start_, end_, x) : x; }

namespace {

// Spans shorter than this (relative to the stretch) are merged into their neighbours.
constexpr double kShortestSpan = 1e-6;
// Degree 7: the composed curves are smooth between their breaks, and a Hermite fit of degree
// 7 (C3, interpolating values and three derivatives) needs far fewer spans than a quintic.
constexpr int kDegree = 7;
// The most pieces a span that strays is cut into at once.
constexpr int kMostPieces = 6;

// The range of coordinate `axis` over the control points (which bounds the curve's).
std::pair<double, double> range(const NurbsCurve2& c, int axis) {
  double lo = c.control_point(0)[axis], hi = lo;
  for (int i = 1; i < c.size(); ++i) {
    lo = std::min(lo, c.control_point(i)[axis]);
    hi = std::max(hi, c.control_point(i)[axis]);
  }
  return {lo, hi};
}

// Within rounding of a constant.
bool is_constant(const NurbsCurve2& c, int axis) {
  const auto [lo, hi] = range(c, axis);
  return hi - lo <= 1e-14 * (1.0 + std::abs(lo));
}

// The map as x -> slope x + offset over the curve's range of coordinate `axis`, where it is
// that within a hundredth of the tolerance (the identity, a constant coordinate, or a range
// too short for the map to bend): applied to the control points it is then exact.
std::optional<std::pair<double, double>> affine_part(const NurbsCurve2& c, int axis, const CoordinateMap& map,
                                                     double tolerance) {
  if (map.is_identity()) return std::pair{1.0, 0.0};
  const auto [lo, hi] = range(c, axis);
  if (hi == lo) return std::pair{0.0, map(lo)};
  // An arc map's second derivative is below 1/2 on pieces of at most a quarter turn, so its
  // chord over a range d strays from it by less than d^2 / 16.
  if ((hi - lo) * (hi - lo) / 16.0 > 1e-2 * tolerance) return std::nullopt;
  const double slope = (map(hi) - map(lo)) / (hi - lo);
  return std::pair{slope, map(lo) - slope * lo};
}

bool is_monotone(const NurbsCurve2& c, int axis) {
  bool up = true, down = true;
  for (int i = 1; i < c.size(); ++i) {
    const double d = c.control_point(i)[axis] - c.control_point(i - 1)[axis];
    up = up && d >= 0.0;
    down = down && d <= 0.0;
  }
  return up || down;
}

// The composed curve t -> (u(c(t).x), v(c(t).y)) with its first three derivatives, on the
// side of the maps' breaks where `inside` lies.
using Jet = std::array<Vec2, 4>;
class MappedCurve {
 public:
  MappedCurve(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v) : c_(c), u_(u), v_(v) {}
  Vec2 operator()(double t) const {
    const Vec2 p = c_.evaluate(t);
    return {u_(p.x()), v_(p.y())};
  }
  Jet jet(double t, const Vec2& inside) const {
    Vec2 d[4];
    c_.derivatives(t, 3, d);
    const std::array<double, 4> m[2] = {u_.jet(d[0].x(), inside.x()), v_.jet(d[0].y(), inside.y())};
    Jet out;
    for (int axis = 0; axis < 2; ++axis) {
      const double c1 = d[1][axis], c2 = d[2][axis], c3 = d[3][axis];
      // The chain rule (Faa di Bruno) up to the third derivative.
      out[0][axis] = m[axis][0];
      out[1][axis] = m[axis][1] * c1;
      out[2][axis] = m[axis][2] * c1 * c1 + m[axis][1] * c2;
      out[3][axis] = m[axis][3] * c1 * c1 * c1 + 3.0 * m[axis][2] * c1 * c2 + m[axis][1] * c3;
    }
    return out;
  }

 private:
  const NurbsCurve2& c_;
  const CoordinateMap& u_;
  const CoordinateMap& v_;
};

using Bezier = std::array<Vec2, kDegree + 1>;

// The Bezier over [a, a + h] with the values and first three derivatives ja, jb at its ends
// (Hermite interpolation of degree 7: the k-th derivative at an end fixes the k-th forward
// difference there).
Bezier hermite_bezier(const Jet& ja, const Jet& jb, double h) {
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
double hermite_error(const MappedCurve& f, double a, const Jet& ja, double b, const Jet& jb,
                     const std::vector<double>& knots, double tolerance) {
  const Bezier bezier = hermite_bezier(ja, jb, b - a);
  double worst = 0.0;
  const auto check = [&](double t) {
    const double e = (bezier_point(bezier, (t - a) / (b - a)) - f(t)).norm();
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
NurbsCurve2 hermite_spline(const std::vector<double>& x, const std::vector<Jet>& left, const std::vector<Jet>& right) {
  const std::size_t n = x.size() - 1;
  std::vector<Bezier> spans;
  for (std::size_t k = 0; k < n; ++k) spans.push_back(hermite_bezier(right[k], left[k + 1], x[k + 1] - x[k]));
  std::vector<double> knots(kDegree + 1, x.front());
  std::vector<Vec2> points(spans.front().begin(), spans.front().begin() + 4);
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

// The fit of f over the stretch [a, b] of c: Hermite splines between c's knots (those where c
// is less than C3), each cut into as many pieces as its error asks for until it stays within
// half the tolerance. A span too short to cut that still strays (the last span of an
// approximated pcurve, a hook shorter than the shortest span whose derivatives are far off the
// rest) gets its chord instead, joined C0. Nothing when `spans` runs out first (or the chord
// strays too); it is decreased by the spans used.
std::optional<NurbsCurve2> fit(const MappedCurve& f, const NurbsCurve2& c, double a, double b, double tolerance,
                               int& spans) {
  // Knots a hair apart (or from the ends: a crossing next to a knot) would only make spans
  // too short to matter.
  const double shortest = kShortestSpan * (b - a);
  // The fit starts from c's knots where c is less than C3 (where f's third derivative, which
  // the fit interpolates, may jump); spans reach over the others, which are checked.
  const std::vector<double> knots = interior_breaks(c.knots(), c.degree());
  std::vector<double> breaks{a};
  for (double k : knots) {
    const bool smooth = c.degree() - multiplicity(c.knots(), k) >= 3;
    if (!smooth && k - breaks.back() > shortest && b - k > shortest) breaks.push_back(k);
  }
  breaks.push_back(b);
  const Vec2 inside = c.evaluate(0.5 * (a + b));
  std::vector<double> x{a};
  std::vector<Jet> left{f.jet(a, inside)}, right;
  Jet start = left.front();
  for (std::size_t s = 1; s < breaks.size(); ++s) {
    // An inner break is a knot where c is C2 but not C3: the span before it ends with the
    // third derivative of its own side, the one after starts with the other's (a C2 join).
    const bool knot = s + 1 < breaks.size();
    const Jet after = f.jet(breaks[s], inside);
    Jet before = after;
    if (knot) {
      before = f.jet(std::nextafter(breaks[s], a), inside);
      std::copy(after.begin(), after.begin() + 3, before.begin());
    }
    // The span from x.back() to the last pending end is fitted or cut, left to right.
    std::vector<std::pair<double, Jet>> pending{{breaks[s], before}};
    while (!pending.empty()) {
      const double lo = x.back(), hi = pending.back().first;
      Jet from = start, to = pending.back().second;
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
        pending.emplace_back(t, f.jet(t, inside));
      }
    }
    if (knot) start = after;
  }
  return hermite_spline(x, left, right);
}

// c's knots where it is C1 or less and the parameters where it crosses a break of either map:
// the composed curve is C2 or better between them, which the Hermite fit follows closely.
std::vector<double> smooth_stretches(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v) {
  const double a = c.first_param(), b = c.last_param();
  std::vector<double> cuts;
  for (double k : interior_breaks(c.knots(), c.degree())) {
    if (c.degree() - multiplicity(c.knots(), k) <= 1) cuts.push_back(k);
  }
  const CoordinateMap* maps[2] = {&u, &v};
  for (int axis = 0; axis < 2; ++axis) {
    for (double x : maps[axis]->breaks()) {
      for (double t : coordinate_crossings(c, axis, x, 1e-12 * (b - a))) cuts.push_back(t);
    }
  }
  const double shortest = kShortestSpan * (b - a);
  cuts.push_back(a);
  cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> out;
  for (double t : cuts) {
    if (t < a || t > b) continue;
    if (!out.empty() && t - out.back() <= shortest) {
      if (t == b) out.back() = b;
      continue;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace

NurbsCurve2 mapped_curve(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v, double tolerance,
                         int max_spans) {
  if (!(tolerance > 0.0)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("mapped_curve: tolerance {} is not positive", tolerance));
  }
  const std::optional<std::pair<double, double>> affine[2] = {affine_part(c, 0, u, tolerance),
                                                              affine_part(c, 1, v, tolerance)};
  if (affine[0] && affine[1]) {
    std::vector<Vec3> points = c.homogeneous_points();
    for (Vec3& h : points) {
      for (int axis = 0; axis < 2; ++axis) h[axis] = affine[axis]->first * h[axis] + affine[axis]->second * h[2];
    }
    return NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(points));
  }
  const bool constant[2] = {is_constant(c, 0), is_constant(c, 1)};
  const MappedCurve f(c, u, v);
  if ((constant[0] && is_monotone(c, 1)) || (constant[1] && is_monotone(c, 0))) {
    return line_segment<2>(f(c.first_param()), f(c.last_param()), c.first_param(), c.last_param());
  }
  std::vector<NurbsCurve2> pieces;
  const std::vector<double> cuts = smooth_stretches(c, u, v);
  int spans = max_spans;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    // Each stretch on its own, so that its ends' derivatives are those of its own side of a
    // corner.
    const NurbsCurve2 stretch = cuts.size() == 2 ? c : segment(c, cuts[s], cuts[s + 1]);
    std::optional<NurbsCurve2> piece = fit(MappedCurve(stretch, u, v), stretch, cuts[s], cuts[s + 1], tolerance, spans);
    if (!piece) {
      throw Error(ErrorCode::kNotConverged,
                  fmt::format("mapped_curve: {} knot spans do not reach the tolerance {}", max_spans, tolerance));
    }
    pieces.push_back(std::move(*piece));
  }
  return pieces.size() == 1 ? pieces.front() : join<2>(pieces, tolerance);
}

}  // namespace brep::geom
