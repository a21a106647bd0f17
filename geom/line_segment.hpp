#pragma once
// Straight segments as degree-1 NURBS curves.

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// From a to b over the parameter interval [t0, t1].
template <int Dim>
NurbsCurve<Dim> line_segment(const typename NurbsCurve<Dim>::Point& a, const typename NurbsCurve<Dim>::Point& b,
                             double t0 = 0.0, double t1 = 1.0);

}  // namespace brep::geom
