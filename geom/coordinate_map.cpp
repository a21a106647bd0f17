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
#include "geom/hermite_fit.hpp"
#include "geom/joining.hpp"
#include "geom/knot_vector.hpp"
#include "geom/line_segment.hpp"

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
using Jet = Jet2;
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
  const std::vector<double> knots = interior_breaks(c.knots(), c.degree());
  std::vector<double> checks, rough;
  int spans = max_spans;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    // Each stretch on its own: the jets at its ends are those of its own side of a corner or
    // of a map's break (the curve is not cut: its knots inside the stretch are its own).
    const double a = cuts[s], b = cuts[s + 1];
    const Vec2 inside = c.evaluate(0.5 * (a + b));
    // The fit starts from c's knots where it is less than C3 (where the composed curve's third
    // derivative, which the fit interpolates, may jump) and checks the others.
    checks.clear();
    rough.clear();
    for (double k : knots) {
      if (k <= a || k >= b) continue;
      checks.push_back(k);
      if (c.degree() - multiplicity(c.knots(), k) < 3) rough.push_back(k);
    }
    const JetCurve jets{.value = [&](double t) { return f(t); },
                        .jet = [&](double t) {
                          const double side = t == a ? std::nextafter(a, b) : t == b ? std::nextafter(b, a) : t;
                          if (side == t || t == c.first_param() || t == c.last_param()) return f.jet(t, inside);
                          Jet j = f.jet(side, inside);
                          j[0] = f(t);
                          return j;
                        }};
    std::optional<NurbsCurve2> piece = hermite_fit(jets, cuts[s], cuts[s + 1], rough, checks, tolerance, spans);
    if (!piece) {
      throw Error(ErrorCode::kNotConverged,
                  fmt::format("mapped_curve: {} knot spans do not reach the tolerance {}", max_spans, tolerance));
    }
    pieces.push_back(std::move(*piece));
  }
  return pieces.size() == 1 ? pieces.front() : join<2>(pieces, tolerance);
}

}  // namespace brep::geom
