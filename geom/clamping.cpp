#include "geom/clamping.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/spline_views.hpp"

namespace brep::geom {

namespace {

template <class P>
void check_period_knots(std::span<const double> t, int degree, std::size_t poles, const char* what) {
  if (degree < 1 || degree > kMaxDegree) {
    throw Error(ErrorCode::kInvalidKnots, fmt::format("{}: degree {} is outside [1, {}]", what, degree, kMaxDegree));
  }
  if (t.size() != poles + 1) {
    throw Error(ErrorCode::kInvalidKnots,
                fmt::format("{}: {} period knots for {} poles: need poles + 1", what, t.size(), poles));
  }
  if (poles < static_cast<std::size_t>(std::max(degree, 2))) {
    throw Error(ErrorCode::kInvalidKnots,
                fmt::format("{}: {} poles are too few for a periodic curve of degree {}", what, poles, degree));
  }
  if (!(t.back() > t.front())) throw Error(ErrorCode::kInvalidKnots, fmt::format("{}: empty period", what));
}

// The unclamped spline of a periodic one: n + p points (P_{j mod n}) and the knots of one
// period extended by p on each side, so that its domain [t_0, t_n] is one period.
// The unclamped spline of a periodic one: n + p points (P_{j mod n}) on the period knots
// extended by p on each side, so that its domain [t_0, t_n] is one period.
template <class P>
detail::Spline<P> unwrap_periodic(int degree, const std::vector<double>& t, const std::vector<P>& poles) {
  const std::size_t n = poles.size();
  detail::Spline<P> s{degree, detail::periodic_knot_vector(degree, t), {}};
  for (std::size_t j = 0; j < n + static_cast<std::size_t>(degree); ++j) s.points.push_back(poles[j % n]);
  return s;
}

template <class P>
detail::Spline<P> clamped(detail::Spline<P> s, const char* what) {
  validate_knots(s.knots, s.degree, s.points.size(), false, what);
  detail::clamp(s);
  return s;
}

template <class P>
detail::Spline<P> to_clamped(int degree, std::vector<double> knots, std::vector<P> points, bool periodic,
                             const char* what) {
  if (periodic) {
    check_period_knots<P>(knots, degree, points.size(), what);
    return clamped(unwrap_periodic(degree, knots, points), what);
  }
  return clamped(detail::Spline<P>{degree, std::move(knots), std::move(points)}, what);
}

}  // namespace

template <int Dim>
NurbsCurve<Dim> clamped_curve(int degree, std::vector<double> knots,
                              std::vector<typename NurbsCurve<Dim>::HPoint> points) {
  return detail::as_curve<Dim>(to_clamped(degree, std::move(knots), std::move(points), false, "clamped_curve"));
}

template <int Dim>
NurbsCurve<Dim> periodic_curve(int degree, std::span<const double> period_knots,
                               std::vector<typename NurbsCurve<Dim>::HPoint> poles) {
  return detail::as_curve<Dim>(to_clamped(degree, std::vector<double>(period_knots.begin(), period_knots.end()),
                                          std::move(poles), true, "periodic_curve"));
}

NurbsSurface clamped_surface(const SurfaceKnots& u, const SurfaceKnots& v, int count_u, int count_v,
                             std::vector<Vec4> net) {
  if (count_u <= 0 || count_v <= 0 || net.size() != static_cast<std::size_t>(count_u * count_v)) {
    throw Error(ErrorCode::kInvalidControlPoints,
                fmt::format("clamped_surface: {} control points for a {} x {} net", net.size(), count_u, count_v));
  }
  // Rows along u first (each "point" one row of count_v homogeneous points).
  std::vector<Eigen::VectorXd> rows;
  for (int i = 0; i < count_u; ++i) {
    Eigen::VectorXd row(4 * count_v);
    for (int j = 0; j < count_v; ++j) row.segment<4>(4 * j) = net[static_cast<std::size_t>(i * count_v + j)];
    rows.push_back(std::move(row));
  }
  auto su = to_clamped(u.degree, u.knots, std::move(rows), u.periodic, "clamped_surface, u direction");
  const int cu = su.size();
  // Then columns along v of the clamped-in-u net.
  std::vector<Eigen::VectorXd> columns;
  for (int j = 0; j < count_v; ++j) {
    Eigen::VectorXd column(4 * cu);
    for (int i = 0; i < cu; ++i) column.segment<4>(4 * i) = su.points[static_cast<std::size_t>(i)].segment<4>(4 * j);
    columns.push_back(std::move(column));
  }
  auto sv = to_clamped(v.degree, v.knots, std::move(columns), v.periodic, "clamped_surface, v direction");
  const int cv = sv.size();
  std::vector<Vec4> out(static_cast<std::size_t>(cu * cv));
  for (int j = 0; j < cv; ++j) {
    for (int i = 0; i < cu; ++i) out[static_cast<std::size_t>(i * cv + j)] = sv.points[static_cast<std::size_t>(j)].segment<4>(4 * i);
  }
  return NurbsSurface::from_homogeneous(su.degree, sv.degree, std::move(su.knots), std::move(sv.knots), cu, cv,
                                        std::move(out));
}

template NurbsCurve<2> clamped_curve<2>(int, std::vector<double>, std::vector<NurbsCurve<2>::HPoint>);
template NurbsCurve<3> clamped_curve<3>(int, std::vector<double>, std::vector<NurbsCurve<3>::HPoint>);
template NurbsCurve<2> periodic_curve<2>(int, std::span<const double>, std::vector<NurbsCurve<2>::HPoint>);
template NurbsCurve<3> periodic_curve<3>(int, std::span<const double>, std::vector<NurbsCurve<3>::HPoint>);

}  // namespace brep::geom
