#pragma once
// A rational Bezier piece of a curve as its bare homogeneous control polygon on [first, last]:
// what subdivision searches (closest points, winding numbers) take apart many times per call,
// without the knot vector, allocation and validation that a NurbsCurve carries.

#include <utility>
#include <vector>

#include "geom/bounding_box.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep::geom {

template <int Dim>
struct BezierPolygon {
  using Point = typename NurbsCurve<Dim>::Point;
  using HPoint = typename NurbsCurve<Dim>::HPoint;

  std::vector<HPoint> points;  // degree + 1 homogeneous control points
  double first = 0.0, last = 1.0;

  int degree() const { return static_cast<int>(points.size()) - 1; }
  Point start() const { return points.front().template head<Dim>() / points.front()[Dim]; }
  Point end() const { return points.back().template head<Dim>() / points.back()[Dim]; }
  // The box of the Euclidean control points: it holds the piece (weights are positive).
  Box<Dim> box() const;
  // The point at curve parameter t in [first, last].
  Point evaluate(double t) const;
  // The two halves at the middle of [first, last].
  std::pair<BezierPolygon, BezierPolygon> halves() const;
};

using BezierPolygon2 = BezierPolygon<2>;
using BezierPolygon3 = BezierPolygon<3>;

extern template struct BezierPolygon<2>;
extern template struct BezierPolygon<3>;

}  // namespace brep::geom
