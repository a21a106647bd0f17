#include "geom/coordinate_map.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/fitting.hpp"
#include "geom/joining.hpp"
#include "geom/knot_vector.hpp"
#include "geom/line_segment.hpp"

namespace brep::geom {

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
// Quintic: the composed curves are smooth between their breaks, and a quintic fit needs far
// fewer control points there than a cubic one.
constexpr int kDegree = 5;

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

class MappedCurve {
 public:
  MappedCurve(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v) : c_(c), u_(u), v_(v) {}
  Eigen::Vector2d operator()(double t) const {
    const Eigen::Vector2d p = c_.evaluate(t);
    return {u_(p.x()), v_(p.y())};
  }

 private:
  const NurbsCurve2& c_;
  const CoordinateMap& u_;
  const CoordinateMap& v_;
};

// The least-squares fit of f over the stretch [a, b] of c, of degree max(kDegree, c's) on
// c's knots there (multiplicities raised with the degree, so the fit is as smooth as c),
// halving every span where the fit strays by more than half the tolerance (checked at the
// samples and halfway between them; the margin covers the error between those). Nothing when
// `spans` runs out first; it is decreased by the spans used.
std::optional<NurbsCurve2> fit(const MappedCurve& f, const NurbsCurve2& c, double a, double b, double tolerance,
                               int& spans) {
  const int p = c.degree(), q = std::max(kDegree, p);
  // Distinct knots inside (a, b) with their multiplicities. Knots a hair apart (or from the
  // ends: a crossing next to a knot) would make spans no sample can pin down, whose control
  // points then fly off (a spike 1e-14 long that the Green integrals of mass properties see).
  const double shortest = kShortestSpan * (b - a);
  std::vector<std::pair<double, int>> inner;
  for (double k : interior_breaks(c.knots(), p)) {
    if (k - (inner.empty() ? a : inner.back().first) > shortest && b - k > shortest) {
      inner.emplace_back(k, multiplicity(c.knots(), k) + q - p);
    }
  }
  constexpr int kSamplesPerSpan = 2 * (kDegree + 1);
  for (;;) {
    if (static_cast<int>(inner.size()) + 1 > spans) return std::nullopt;
    std::vector<double> knots(static_cast<std::size_t>(q + 1), a), breaks{a};
    for (const auto& [k, mult] : inner) {
      knots.insert(knots.end(), static_cast<std::size_t>(mult), k);
      breaks.push_back(k);
    }
    knots.insert(knots.end(), static_cast<std::size_t>(q + 1), b);
    breaks.push_back(b);
    std::vector<double> t;
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
      for (int i = 0; i < kSamplesPerSpan; ++i) t.push_back(breaks[s] + (breaks[s + 1] - breaks[s]) * i / kSamplesPerSpan);
    }
    t.push_back(b);
    std::vector<Eigen::Vector2d> points;
    for (double x : t) points.push_back(f(x));
    std::optional<NurbsCurve2> fitted;
    try {
      fitted = least_squares_on_knots<2>(points, q, std::move(knots), t);
    } catch (const Error& e) {
      if (e.code() != ErrorCode::kSingular) throw;
      return std::nullopt;
    }
    const NurbsCurve2& curve = *fitted;
    std::vector<std::pair<double, int>> refined;
    bool fits = true;
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
      double error = 0.0;
      for (int i = 0; i < kSamplesPerSpan && error <= 0.5 * tolerance; ++i) {
        const std::size_t k = s * kSamplesPerSpan + static_cast<std::size_t>(i);
        const double mid = 0.5 * (t[k] + t[k + 1]);
        error = std::max({error, (curve.evaluate(t[k]) - points[k]).norm(), (curve.evaluate(mid) - f(mid)).norm()});
      }
      if (s > 0) refined.push_back(inner[s - 1]);
      if (error > 0.5 * tolerance) {
        fits = false;
        refined.emplace_back(0.5 * (breaks[s] + breaks[s + 1]), 1);
        if (!(refined.back().first > breaks[s] && refined.back().first < breaks[s + 1])) return std::nullopt;
      }
    }
    if (fits) {
      spans -= static_cast<int>(inner.size()) + 1;
      return fitted;
    }
    inner = std::move(refined);
  }
}

// c's knots where it is C1 or less and the parameters where it crosses a break of either map:
// the composed curve is C2 or better between them, which a quintic fit follows closely.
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
    std::optional<NurbsCurve2> piece = fit(f, c, cuts[s], cuts[s + 1], tolerance, spans);
    if (!piece) {
      throw Error(ErrorCode::kNotConverged,
                  fmt::format("mapped_curve: {} knot spans do not reach the tolerance {}", max_spans, tolerance));
    }
    pieces.push_back(std::move(*piece));
  }
  return pieces.size() == 1 ? pieces.front() : join<2>(pieces, tolerance);
}

}  // namespace brep::geom
