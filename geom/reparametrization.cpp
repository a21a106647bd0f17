#include "geom/reparametrization.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/spline_views.hpp"

namespace brep::geom {

namespace {

void check_interval(double a, double b) {
  if (!(std::isfinite(a) && std::isfinite(b) && a < b)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("reparametrized: [{}, {}] is not an interval", a, b));
  }
}

}  // namespace

template <int Dim>
NurbsCurve<Dim> reversed(const NurbsCurve<Dim>& c) {
  auto s = detail::as_spline(c);
  detail::reverse(s);
  return detail::as_curve<Dim>(std::move(s));
}

template <int Dim>
NurbsCurve<Dim> reparametrized(const NurbsCurve<Dim>& c, double a, double b) {
  check_interval(a, b);
  auto s = detail::as_spline(c);
  detail::reparametrize(s, a, b);
  return detail::as_curve<Dim>(std::move(s));
}

NurbsSurface reversed(const NurbsSurface& surface, Direction d) {
  auto s = detail::as_spline(surface, d);
  detail::reverse(s);
  return detail::as_surface(surface, d, std::move(s));
}

NurbsSurface reparametrized(const NurbsSurface& surface, Direction d, double a, double b) {
  check_interval(a, b);
  auto s = detail::as_spline(surface, d);
  detail::reparametrize(s, a, b);
  return detail::as_surface(surface, d, std::move(s));
}

NurbsSurface swapped_uv(const NurbsSurface& s) {
  std::vector<Vec4> net(s.homogeneous_points().size());
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) net[static_cast<std::size_t>(j * s.count_u() + i)] = s.homogeneous_point(i, j);
  }
  return NurbsSurface::from_homogeneous(s.degree_v(), s.degree_u(), s.knots_v(), s.knots_u(), s.count_v(),
                                        s.count_u(), std::move(net));
}

template NurbsCurve<2> reversed(const NurbsCurve<2>&);
template NurbsCurve<3> reversed(const NurbsCurve<3>&);
template NurbsCurve<2> reparametrized(const NurbsCurve<2>&, double, double);
template NurbsCurve<3> reparametrized(const NurbsCurve<3>&, double, double);

}  // namespace brep::geom
