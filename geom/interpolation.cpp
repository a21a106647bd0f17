#include "geom/interpolation.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/clamping.hpp"
#include "geom/detail/collocation.hpp"
#include "geom/detail/spline.hpp"

namespace brep::geom {

template <int Dim>
std::vector<double> chordal_parameters(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed,
                                       double exponent) {
  const std::size_t n = points.size();
  const std::size_t gaps = closed ? n : n - 1;
  std::vector<double> t(gaps + 1, 0.0);
  for (std::size_t i = 0; i < gaps; ++i) {
    const double chord = (points[(i + 1) % n] - points[i]).norm();
    if (!(chord > 0.0)) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("interpolation: points {} and {} coincide", i, (i + 1) % n));
    }
    t[i + 1] = t[i] + std::pow(chord, exponent);
  }
  const double total = t.back();
  for (double& x : t) x /= total;
  t.back() = 1.0;
  return t;
}

template <int Dim>
NurbsCurve<Dim> interpolate_cubic(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed) {
  const std::size_t n = points.size();
  if (n < (closed ? 3u : 2u)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("interpolation: {} points are too few for a {} curve (need {})", n,
                            closed ? "closed" : "open", closed ? 3 : 2));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("interpolation: point {} is not finite", i));
    }
  }
  return interpolate_cubic<Dim>(points, closed, centripetal_parameters<Dim>(points, closed));
}

InterpolatedColumns interpolate_cubic_columns(const Eigen::MatrixXd& values, bool closed, std::span<const double> params) {
  const std::size_t n = static_cast<std::size_t>(values.rows());
  if (n < (closed ? 3u : 2u) || params.size() != (closed ? n + 1 : n)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("interpolation: {} points and {} parameters for a {} curve", n, params.size(),
                            closed ? "closed" : "open"));
  }
  for (std::size_t i = 0; i + 1 < params.size(); ++i) {
    if (!(params[i] < params[i + 1])) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("interpolation: parameters {} and {} do not increase", i, i + 1));
    }
  }
  const std::vector<double> t(params.begin(), params.end());
  InterpolatedColumns out;
  out.periodic = closed;
  if (closed) {
    // Periodic cubic with the parameters as its knots: n poles, period knots t_0..t_n.
    out.degree = 3;
    const std::vector<double> at(t.begin(), t.end() - 1);
    out.poles = detail::solve_collocation(3, detail::periodic_knot_vector(3, t), at, values, static_cast<int>(n));
    out.knots = t;
    return out;
  }
  const int p = static_cast<int>(std::min<std::size_t>(3, n - 1));
  std::vector<double> knots(static_cast<std::size_t>(p + 1), t.front());
  for (std::size_t j = 1; j + p < n; ++j) {
    double sum = 0.0;
    for (std::size_t i = j; i < j + static_cast<std::size_t>(p); ++i) sum += t[i];
    knots.push_back(sum / p);
  }
  knots.insert(knots.end(), static_cast<std::size_t>(p + 1), t.back());
  out.degree = p;
  out.poles = detail::solve_collocation(p, knots, t, values);
  out.knots = std::move(knots);
  return out;
}

template <int Dim>
NurbsCurve<Dim> curve_of_columns(const InterpolatedColumns& s, int first_column) {
  using HPoint = typename NurbsCurve<Dim>::HPoint;
  std::vector<HPoint> poles;
  for (Eigen::Index i = 0; i < s.poles.rows(); ++i) {
    HPoint h;
    h << s.poles.row(i).segment(first_column, Dim).transpose(), 1.0;
    poles.push_back(h);
  }
  if (s.periodic) return periodic_curve<Dim>(s.degree, s.knots, std::move(poles));
  return NurbsCurve<Dim>::from_homogeneous(s.degree, s.knots, std::move(poles));
}

template <int Dim>
NurbsCurve<Dim> interpolate_cubic(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed,
                                  std::span<const double> params) {
  Eigen::MatrixXd values(static_cast<Eigen::Index>(points.size()), Dim);
  for (std::size_t i = 0; i < points.size(); ++i) values.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return curve_of_columns<Dim>(interpolate_cubic_columns(values, closed, params), 0);
}

template std::vector<double> chordal_parameters<2>(std::span<const NurbsCurve<2>::Point>, bool, double);
template std::vector<double> chordal_parameters<3>(std::span<const NurbsCurve<3>::Point>, bool, double);
template NurbsCurve<2> interpolate_cubic<2>(std::span<const NurbsCurve<2>::Point>, bool);
template NurbsCurve<3> interpolate_cubic<3>(std::span<const NurbsCurve<3>::Point>, bool);
template NurbsCurve<2> interpolate_cubic<2>(std::span<const NurbsCurve<2>::Point>, bool, std::span<const double>);
template NurbsCurve<3> interpolate_cubic<3>(std::span<const NurbsCurve<3>::Point>, bool, std::span<const double>);
template NurbsCurve<2> curve_of_columns<2>(const InterpolatedColumns&, int);
template NurbsCurve<3> curve_of_columns<3>(const InterpolatedColumns&, int);

}  // namespace brep::geom
