#pragma once
// Cubic B-spline interpolation through points, open or closed, with centripetal
// parametrisation (Lee 1989; the smooth-connection seed, eq. 2-3).

#include <span>
#include <vector>

#include <Eigen/Core>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// Parameters in [0, 1] with gaps proportional to the chord lengths raised to `exponent`
// (1: chord length, 0.5: centripetal). With `closed`, one more gap (back to the first point)
// and the last parameter 1 is that of the first point again: n + 1 values for n points.
template <int Dim>
std::vector<double> chordal_parameters(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed,
                                       double exponent);

template <int Dim>
std::vector<double> centripetal_parameters(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed) {
  return chordal_parameters<Dim>(points, closed, 0.5);
}

// The cubic through the points at centripetal parameters. Open: knots by averaging (The
// NURBS Book, 9.8), at least 2 points (2 or 3 points give a curve of lower degree). Closed:
// the periodic cubic with knots at the parameters, C2 everywhere, including where it closes;
// at least 3 points; the first point is not repeated at the end. Throws brep::Error on
// coincident consecutive points.
template <int Dim>
NurbsCurve<Dim> interpolate_cubic(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed);
// The same at given increasing parameters (n values open, n + 1 closed: the last one is where
// the curve returns to the first point); the curve runs over [params.front(), params.back()].
template <int Dim>
NurbsCurve<Dim> interpolate_cubic(std::span<const typename NurbsCurve<Dim>::Point> points, bool closed,
                                  std::span<const double> params);

// Several curves through the same parameters at once: the columns of `values` (one row per
// point) interpolated as above with one solve, for curves that share their parametrisation (a
// 3D curve and its pcurves). curve_of_columns makes the curve of columns [first, first + Dim).
struct InterpolatedColumns {
  int degree = 3;
  bool periodic = false;
  std::vector<double> knots;  // the clamped knot vector, or the period knots when periodic
  Eigen::MatrixXd poles;      // one row per control point, the columns of `values`
};
InterpolatedColumns interpolate_cubic_columns(const Eigen::MatrixXd& values, bool closed, std::span<const double> params);
template <int Dim>
NurbsCurve<Dim> curve_of_columns(const InterpolatedColumns& s, int first_column);

}  // namespace brep::geom
