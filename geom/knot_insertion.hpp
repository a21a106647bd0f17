#pragma once
// Knot insertion and refinement: more control points, the same shape.

#include <span>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// Inserts u `times` times. Throws brep::Error when u lies outside the domain or its
// multiplicity would exceed the degree.
template <int Dim>
NurbsCurve<Dim> insert_knot(const NurbsCurve<Dim>& c, double u, int times = 1);

// Inserts every value of `knots` (sorted or not, repeats allowed) once.
template <int Dim>
NurbsCurve<Dim> refine_knots(const NurbsCurve<Dim>& c, std::span<const double> knots);

NurbsSurface insert_knot(const NurbsSurface& s, Direction d, double t, int times = 1);
NurbsSurface refine_knots(const NurbsSurface& s, Direction d, std::span<const double> knots);

}  // namespace brep::geom
