#pragma once
// Splitting at a parameter and extraction into rational Bezier pieces.

#include <utility>
#include <vector>

#include "geom/bezier_patch.hpp"
#include "geom/bezier_polygon.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// The curve on [first, u] and on [u, last]; u strictly inside the domain, else brep::Error.
template <int Dim>
std::pair<NurbsCurve<Dim>, NurbsCurve<Dim>> split(const NurbsCurve<Dim>& c, double u);

// The curve on [a, b], first <= a < b <= last, else brep::Error.
template <int Dim>
NurbsCurve<Dim> segment(const NurbsCurve<Dim>& c, double a, double b);

// The surface on the two sides of the isoparametric line at t along d.
std::pair<NurbsSurface, NurbsSurface> split(const NurbsSurface& s, Direction d, double t);

// The surface on [a, b] along d (the whole range across), first <= a < b <= last, else
// brep::Error. Knot insertion only: the piece keeps the parameters and the shape of the part.
NurbsSurface segment(const NurbsSurface& s, Direction d, double a, double b);

// The rational Bezier segments of the curve in parameter order, each a NurbsCurve with knots
// [a]*(p+1) + [b]*(p+1) on its own knot span [a, b].
template <int Dim>
std::vector<NurbsCurve<Dim>> bezier_segments(const NurbsCurve<Dim>& c);

// The same pieces as bare control polygons (bezier_polygon.hpp), for searches that
// subdivide them: no knot vectors, no validation.
template <int Dim>
std::vector<BezierPolygon<Dim>> bezier_polygons(const NurbsCurve<Dim>& c);

// The rational Bezier patches of the surface, u-major order (patch (i, j) at i * spans_v + j).
std::vector<BezierPatch> bezier_patches(const NurbsSurface& s);

}  // namespace brep::geom
