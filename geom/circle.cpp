#include "geom/circle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::geom {

namespace {

// The number of equal pieces of at most a quarter turn the arc is made of.
int arc_pieces(double start, double end) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  const double sweep = end - start;
  if (!(std::isfinite(start) && std::isfinite(end) && sweep > 0.0 && sweep <= kMaxArcTurns * kTurn * (1.0 + 1e-15))) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("circle arc: sweep from {} to {} is not in (0, {} turns]", start, end, kMaxArcTurns));
  }
  return std::max(1, static_cast<int>(std::ceil(sweep / (0.5 * std::numbers::pi) - 1e-12)));
}

}  // namespace

UnitArc unit_arc(double start, double end) {
  const int arcs = arc_pieces(start, end);
  const double step = (end - start) / arcs;
  const double w_mid = std::cos(0.5 * step);
  UnitArc arc;
  arc.knots.assign(3, start);
  arc.points.emplace_back(std::cos(start), std::sin(start));
  arc.weights.push_back(1.0);
  for (int i = 0; i < arcs; ++i) {
    const double mid = start + (i + 0.5) * step;
    const double stop = i + 1 == arcs ? end : start + (i + 1) * step;
    arc.points.emplace_back(std::cos(mid) / w_mid, std::sin(mid) / w_mid);
    arc.weights.push_back(w_mid);
    arc.points.emplace_back(std::cos(stop), std::sin(stop));
    arc.weights.push_back(1.0);
    if (i + 1 < arcs) arc.knots.insert(arc.knots.end(), 2, stop);
  }
  arc.knots.insert(arc.knots.end(), 3, end);
  return arc;
}

double unit_arc_parameter(double start, double end, double angle) {
  return unit_arc_parameter_jet(start, end, angle, angle)[0];
}

std::array<double, 4> unit_arc_parameter_jet(double start, double end, double angle, double inside) {
  const int arcs = arc_pieces(start, end);
  const double step = (end - start) / arcs;
  // A rational quadratic arc with end weights 1 is the stereographic (tangent half-angle)
  // parametrisation of its piece: tan((angle - mid) / 2) runs linearly from -tan(step / 4)
  // to tan(step / 4). Angles just outside the arc extend its first or last piece.
  const int i = std::clamp(static_cast<int>(std::floor((inside - start) / step)), 0, arcs - 1);
  const double piece_start = i == 0 ? start : start + i * step;
  const double mid = start + (i + 0.5) * step;
  const double t = std::tan(0.5 * (angle - mid)), scale = 1.0 / std::tan(0.25 * step);
  // d tan(x / 2) / dx = (1 + tan^2) / 2.
  const double slope = 0.25 * step * scale * (1.0 + t * t);
  return {piece_start + 0.5 * (1.0 + t * scale) * step, slope, slope * t, 0.5 * slope * (3.0 * t * t + 1.0)};
}

template <int Dim>
NurbsCurve<Dim> circle_arc(const typename NurbsCurve<Dim>::Point& center, const typename NurbsCurve<Dim>::Point& x_axis,
                           const typename NurbsCurve<Dim>::Point& y_axis, double radius, double start, double end) {
  constexpr double kOrthonormal = 1e-12;
  if (std::abs(x_axis.norm() - 1.0) > kOrthonormal || std::abs(y_axis.norm() - 1.0) > kOrthonormal ||
      std::abs(x_axis.dot(y_axis)) > kOrthonormal) {
    throw Error(ErrorCode::kInvalidArgument, "circle arc: the axes are not orthonormal");
  }
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("circle arc: radius {} is not positive", radius));
  }
  UnitArc arc = unit_arc(start, end);
  std::vector<typename NurbsCurve<Dim>::Point> points;
  for (const auto& q : arc.points) points.push_back(center + radius * (q.x() * x_axis + q.y() * y_axis));
  return NurbsCurve<Dim>(2, std::move(arc.knots), std::move(points), std::move(arc.weights));
}

template <int Dim>
NurbsCurve<Dim> circle(const typename NurbsCurve<Dim>::Point& center, const typename NurbsCurve<Dim>::Point& x_axis,
                       const typename NurbsCurve<Dim>::Point& y_axis, double radius) {
  return circle_arc<Dim>(center, x_axis, y_axis, radius, 0.0, 2.0 * std::numbers::pi);
}

template NurbsCurve<2> circle_arc<2>(const Eigen::Vector2d&, const Eigen::Vector2d&, const Eigen::Vector2d&, double,
                                     double, double);
template NurbsCurve<3> circle_arc<3>(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&, double,
                                     double, double);
template NurbsCurve<2> circle<2>(const Eigen::Vector2d&, const Eigen::Vector2d&, const Eigen::Vector2d&, double);
template NurbsCurve<3> circle<3>(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&, double);

}  // namespace brep::geom
