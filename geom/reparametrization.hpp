#pragma once
// Reversal and affine reparametrisation: the same point set, another parametrisation.

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// c(first + last - u).
template <int Dim>
NurbsCurve<Dim> reversed(const NurbsCurve<Dim>& c);
// The same curve on [a, b] (a < b), mapped affinely.
template <int Dim>
NurbsCurve<Dim> reparametrized(const NurbsCurve<Dim>& c, double a, double b);

NurbsSurface reversed(const NurbsSurface& s, Direction d);
NurbsSurface reparametrized(const NurbsSurface& s, Direction d, double a, double b);
// S'(v, u) = S(u, v): the normal flips.
NurbsSurface swapped_uv(const NurbsSurface& s);

}  // namespace brep::geom
