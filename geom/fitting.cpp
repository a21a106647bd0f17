#include "geom/fitting.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/closest_point.hpp"
#include "geom/detail/banded_cholesky.hpp"
#include "geom/interpolation.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom {

template <int Dim>
NurbsCurve<Dim> least_squares_curve(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                    int control_points, std::span<const double> params) {
  using Point = typename NurbsCurve<Dim>::Point;
  const int m = static_cast<int>(points.size());
  const int n = control_points;
  if (degree < 1 || degree > kMaxDegree || n < degree + 1 || m < n) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("fit_least_squares: {} points cannot determine {} control points of degree {} "
                            "(need points >= control points >= degree + 1)",
                            m, n, degree));
  }
  std::vector<double> t;
  if (params.empty()) {
    t = chordal_parameters<Dim>(points, false, 1.0);
  } else {
    if (static_cast<int>(params.size()) != m) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("fit_least_squares: {} parameters for {} points", params.size(), m));
    }
    t.assign(params.begin(), params.end());
    for (int i = 1; i < m; ++i) {
      if (!(t[static_cast<std::size_t>(i)] > t[static_cast<std::size_t>(i - 1)])) {
        throw Error(ErrorCode::kInvalidArgument, fmt::format("fit_least_squares: parameter {} does not increase", i));
      }
    }
  }
  const double a = t.front();
  const double b = t.back();
  // Knots: eq. 9.69, so that each span holds parameters (the normal equations stay regular).
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), a);
  const double d = static_cast<double>(m) / (n - degree);
  for (int j = 1; j < n - degree; ++j) {
    const int i = static_cast<int>(j * d);
    const double alpha = j * d - i;
    knots.push_back((1.0 - alpha) * t[static_cast<std::size_t>(i - 1)] + alpha * t[static_cast<std::size_t>(i)]);
  }
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), b);

  // Unknowns: the inner control points 1..n-2; the ends interpolate the end points.
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(m, n);
  double row[kMaxDegree + 1];
  for (int i = 0; i < m; ++i) {
    const int span = find_span(knots, degree, t[static_cast<std::size_t>(i)]);
    basis_functions(knots, span, degree, t[static_cast<std::size_t>(i)], row);
    for (int j = 0; j <= degree; ++j) basis(i, span - degree + j) = row[j];
  }
  Eigen::MatrixXd data(m, Dim);
  for (int i = 0; i < m; ++i) data.row(i) = points[static_cast<std::size_t>(i)].transpose();
  Eigen::MatrixXd ctrl(n, Dim);
  ctrl.row(0) = data.row(0);
  ctrl.row(n - 1) = data.row(m - 1);
  if (n > 2) {
    const Eigen::MatrixXd inner = basis.block(1, 1, m - 2, n - 2);
    const Eigen::MatrixXd rhs = data.block(1, 0, m - 2, Dim) - basis.block(1, 0, m - 2, 1) * ctrl.row(0) -
                                basis.block(1, n - 1, m - 2, 1) * ctrl.row(n - 1);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(inner);
    if (qr.rank() < n - 2) {
      throw Error(ErrorCode::kSingular, "fit_least_squares: the data do not determine the control points");
    }
    ctrl.block(1, 0, n - 2, Dim) = qr.solve(rhs);
  }
  std::vector<Point> ctrl_points(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) ctrl_points[static_cast<std::size_t>(j)] = ctrl.row(j).transpose();
  return NurbsCurve<Dim>(degree, std::move(knots), std::move(ctrl_points));
}

template <int Dim>
CurveFit<Dim> fit_least_squares(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                int control_points, std::span<const double> params) {
  NurbsCurve<Dim> curve = least_squares_curve<Dim>(points, degree, control_points, params);
  const int m = static_cast<int>(points.size());
  double worst = 0.0;
  for (int i = 0; i < m; ++i) worst = std::max(worst, closest_point(curve, points[static_cast<std::size_t>(i)]).distance);
  return {std::move(curve), worst};
}

template <int Dim>
NurbsCurve<Dim> least_squares_on_knots(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                       std::vector<double> knots, std::span<const double> params) {
  using Point = typename NurbsCurve<Dim>::Point;
  const int m = static_cast<int>(points.size());
  const int n = static_cast<int>(knots.size()) - degree - 1;
  validate_knots(knots, degree, static_cast<std::size_t>(std::max(n, 0)), true, "least_squares_on_knots");
  if (static_cast<int>(params.size()) != m || m < n || n < 2) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("least_squares_on_knots: {} points and {} parameters for {} control points", m,
                            params.size(), n));
  }
  std::vector<Point> ctrl(static_cast<std::size_t>(n), Point::Zero());
  ctrl.front() = points.front();
  ctrl.back() = points.back();
  if (n > 2) {
    // Unknowns: control points 1..n-2. Each row touches degree + 1 neighbours, so N^T N is
    // banded.
    detail::BandedSystem normal(n - 2, degree, Dim);
    double row[kMaxDegree + 1];
    for (int i = 1; i + 1 < m; ++i) {
      const double t = params[static_cast<std::size_t>(i)];
      const int span = find_span(knots, degree, t);
      basis_functions(knots, span, degree, t, row);
      Point r = points[static_cast<std::size_t>(i)];
      for (int j = 0; j <= degree; ++j) {
        const int k = span - degree + j;
        if (k == 0) r -= row[j] * ctrl.front();
        if (k == n - 1) r -= row[j] * ctrl.back();
      }
      for (int j = 0; j <= degree; ++j) {
        const int a = span - degree + j - 1;
        if (a < 0 || a >= n - 2) continue;
        normal.rhs().row(a) += row[j] * r.transpose();
        for (int l = 0; l <= j; ++l) {
          const int b = span - degree + l - 1;
          if (b >= 0) normal.add(a, b, row[j] * row[l]);
        }
      }
    }
    Eigen::MatrixXd x;
    if (!normal.solve(x)) {
      throw Error(ErrorCode::kSingular, "least_squares_on_knots: the data do not determine the control points");
    }
    for (int j = 1; j + 1 < n; ++j) ctrl[static_cast<std::size_t>(j)] = x.row(j - 1).transpose();
  }
  return NurbsCurve<Dim>(degree, std::move(knots), std::move(ctrl));
}

template NurbsCurve<2> least_squares_on_knots<2>(std::span<const NurbsCurve<2>::Point>, int, std::vector<double>,
                                                 std::span<const double>);
template NurbsCurve<3> least_squares_on_knots<3>(std::span<const NurbsCurve<3>::Point>, int, std::vector<double>,
                                                 std::span<const double>);
template NurbsCurve<2> least_squares_curve<2>(std::span<const NurbsCurve<2>::Point>, int, int,
                                              std::span<const double>);
template NurbsCurve<3> least_squares_curve<3>(std::span<const NurbsCurve<3>::Point>, int, int,
                                              std::span<const double>);
template CurveFit<2> fit_least_squares<2>(std::span<const NurbsCurve<2>::Point>, int, int, std::span<const double>);
template CurveFit<3> fit_least_squares<3>(std::span<const NurbsCurve<3>::Point>, int, int, std::span<const double>);

}  // namespace brep::geom
