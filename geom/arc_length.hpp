#pragma once
// Arc length by adaptive Gauss-Legendre quadrature of |C'(u)| over each knot span.

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

struct ArcLengthOptions {
  double relative_tolerance = 1e-12;  // of the length of each knot span
  int max_depth = 30;                 // nested bisections: bounds the work near cusps
  int max_bisections = 100000;        // bisections of one call in all
};

// Length of the curve on [a, b] (a <= b inside the domain); the whole curve by default.
template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, double a, double b, const ArcLengthOptions& options = {});
template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, const ArcLengthOptions& options = {});

}  // namespace brep::geom
