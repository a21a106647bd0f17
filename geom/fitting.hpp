#pragma once
// Least-squares B-spline fitting of point sequences, with the deviation it achieved.

#include <span>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

template <int Dim>
struct CurveFit {
  NurbsCurve<Dim> curve;
  // Largest distance from a data point to the curve (to its closest point, not to the curve
  // point at the data point's parameter, which also counts slip along the curve).
  double max_deviation = 0.0;
};

// A degree-p curve with `control_points` control points through the first and last data
// points, nearest to the rest in the least-squares sense (The NURBS Book, 9.4.1), at
// chord-length parameters, the usual choice for dense data (or the given ones, increasing). Knots by the averaging
// of eq. 9.69 so that every knot span holds data. Throws brep::Error when the data cannot
// determine the curve (fewer points than control points, coincident neighbours).
template <int Dim>
CurveFit<Dim> fit_least_squares(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                int control_points, std::span<const double> params = {});
// The same curve without measuring its deviation (a closest-point search per data point),
// for callers that check the fit their own way.
template <int Dim>
NurbsCurve<Dim> least_squares_curve(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                    int control_points, std::span<const double> params = {});

// The least-squares curve on a given clamped knot vector, through the first and last points,
// at the given increasing parameters (which must span the knots' domain and put enough data
// in every span: degree + 1 points a span is always enough). Solved by the banded normal
// equations, in time linear in the number of control points. Throws brep::Error when the
// data do not determine the control points.
template <int Dim>
NurbsCurve<Dim> least_squares_on_knots(std::span<const typename NurbsCurve<Dim>::Point> points, int degree,
                                       std::vector<double> knots, std::span<const double> params);

}  // namespace brep::geom
