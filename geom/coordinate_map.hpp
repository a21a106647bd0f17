#pragma once
// Curves in a parameter plane carried over to another parametrisation of the same surface,
// one coordinate at a time: an analytic surface's angle becomes the parameter of the exact
// rational arc that replaces its circles. Import uses it for the pcurves of cylinders, cones,
// spheres and tori.

#include <array>
#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// A monotone increasing map of one coordinate: the identity, or the angle of unit_arc(start,
// end) to its parameter (smooth inside each arc piece, only C1 across their knots).
class CoordinateMap {
 public:
  static CoordinateMap identity() { return {}; }
  static CoordinateMap arc(double start, double end);

  bool is_identity() const { return !arc_; }
  double operator()(double x) const;
  // The value and the first three derivatives at x, on the side of the breaks where
  // `inside` lies (the map is only C1 at a break).
  std::array<double, 4> jet(double x, double inside) const;
  // Where the map is only C1 (the arc's inner knots, where it agrees with the angle).
  const std::vector<double>& breaks() const { return breaks_; }

 private:
  bool arc_ = false;
  double start_ = 0.0, end_ = 0.0;
  std::vector<double> breaks_;
};

// The curve t -> (u(c(t).x), v(c(t).y)) over c's parameter interval. Exact where it can be
// (a coordinate that is constant, or whose map is the identity or nearly affine over the
// curve, and straight isolines, which become lines between the mapped ends); otherwise a C3
// B-spline of degree 7 on c's knots, halved where needed, that interpolates the exact
// curve's values and first three derivatives at its knots, joined C0 where c crosses a map's
// break or has a corner, within `tolerance` of the exact curve at c's parameters. Throws brep::Error
// (kNotConverged) when `max_spans` knot spans do not reach the tolerance.
NurbsCurve2 mapped_curve(const NurbsCurve2& c, const CoordinateMap& u, const CoordinateMap& v, double tolerance,
                         int max_spans = 4096);

}  // namespace brep::geom
