#pragma once
// Joining curves end to end into one B-spline.

#include <span>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

// One curve through the pieces in order: piece k + 1 must start at the parameter where piece
// k ends and at its end point (within `tolerance`); lower degrees are elevated to the highest.
// The result is C0 (a knot of multiplicity = degree) at each join, which lets a curve follow a
// kink or a jump in its second derivative exactly. Rational pieces are rescaled so that the
// weights agree at the joins. Throws brep::Error when the pieces do not meet.
template <int Dim>
NurbsCurve<Dim> join(std::span<const NurbsCurve<Dim>> pieces, double tolerance);

// A closed curve (ending where it starts) restarted at parameter t: the same loop from c(t)
// round to c(t), over [t, t + last - first]; C0 at the old start. t at either end: c itself.
template <int Dim>
NurbsCurve<Dim> rotated(const NurbsCurve<Dim>& c, double t);

}  // namespace brep::geom
