#pragma once
// Arc length by adaptive Gauss-Legendre quadrature of |C'(u)| over each knot span.

#include "geom/adaptive_quadrature.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// Length of the curve on [a, b] (a <= b inside the domain); the whole curve by default.
template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, double a, double b, const QuadratureOptions& options = {});
template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, const QuadratureOptions& options = {});

}  // namespace brep::geom
