#pragma once
// Exact rational quadratic circles and arcs (The NURBS Book, A7.1).

#include <array>
#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// The most turns an arc may make: a thread's helical strip lies on a cylinder over a few
// turns; the bound keeps the piece count finite.
inline constexpr int kMaxArcTurns = 64;

// An arc of the unit circle from angle `start` to `end` (radians, end > start, at most
// kMaxArcTurns turns; past one turn it covers the circle again) as rational quadratic pieces
// of at most a quarter turn each: control point k is
// (cos_k, sin_k) with weight w_k, the curve's parameter runs over [start, end] and agrees
// with the angle at the knots.
struct UnitArc {
  std::vector<double> knots;
  std::vector<Eigen::Vector2d> points;  // Euclidean
  std::vector<double> weights;
};
UnitArc unit_arc(double start, double end);
// The parameter of unit_arc(start, end) at which the arc is at `angle` (the inverse of its
// parametrisation; exact to rounding, monotone, and the identity at the knots).
double unit_arc_parameter(double start, double end, double angle);
// The same with its first three derivatives along the angle, on the piece of the arc that
// holds the angle `inside` (at a knot between pieces the map is only C1: the piece decides
// the higher derivatives).
std::array<double, 4> unit_arc_parameter_jet(double start, double end, double angle, double inside);

// The arc center + r (cos a * x_axis + sin a * y_axis), a in [start, end]; x_axis and
// y_axis orthonormal (checked).
template <int Dim>
NurbsCurve<Dim> circle_arc(const typename NurbsCurve<Dim>::Point& center, const typename NurbsCurve<Dim>::Point& x_axis,
                           const typename NurbsCurve<Dim>::Point& y_axis, double radius, double start, double end);

// The full circle, parameter over [0, 2 pi].
template <int Dim>
NurbsCurve<Dim> circle(const typename NurbsCurve<Dim>::Point& center, const typename NurbsCurve<Dim>::Point& x_axis,
                       const typename NurbsCurve<Dim>::Point& y_axis, double radius);

}  // namespace brep::geom
