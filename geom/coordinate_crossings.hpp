#pragma once
// Where a 2D curve crosses a line u = c or v = c: the parameters, found by Bezier subdivision
// (the convex hull brackets every root) and Newton polishing. Used to cut quadratures at the
// knot lines of the surface a trim curve lies on, where the integrand has kinks.

#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// Parameters t (sorted, distinct up to `parametric_tolerance`) where coordinate `axis` (0 for
// u, 1 for v) of c(t) equals `value`; stretches that run along the line are not reported.
std::vector<double> coordinate_crossings(const NurbsCurve2& c, int axis, double value, double parametric_tolerance);

}  // namespace brep::geom
