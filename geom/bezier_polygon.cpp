#include "geom/bezier_polygon.hpp"

#include "geom/detail/de_casteljau.hpp"

namespace brep::geom {

template <int Dim>
Box<Dim> BezierPolygon<Dim>::box() const {
  Box<Dim> b;
  for (const HPoint& h : points) b.extend(h.template head<Dim>() / h[Dim]);
  return b;
}

template <int Dim>
typename BezierPolygon<Dim>::Point BezierPolygon<Dim>::evaluate(double t) const {
  const double s = last > first ? (t - first) / (last - first) : 0.0;
  const HPoint h = detail::de_casteljau_point(points.data(), 1, degree(), s);
  return h.template head<Dim>() / h[Dim];
}

template <int Dim>
std::pair<BezierPolygon<Dim>, BezierPolygon<Dim>> BezierPolygon<Dim>::halves() const {
  const double middle = 0.5 * (first + last);
  std::pair<BezierPolygon, BezierPolygon> out{{points, first, middle}, {points, middle, last}};
  detail::de_casteljau_split(points.data(), 1, degree(), 0.5, out.first.points.data(), out.second.points.data());
  return out;
}

template struct BezierPolygon<2>;
template struct BezierPolygon<3>;

}  // namespace brep::geom
