#pragma once
// Boxes that hold curves and surfaces. Weights are positive, so a rational entity lies in the
// convex hull of its Euclidean control points: their box holds it. The boxes of the Bezier
// pieces are much tighter than the box of the whole net.

#include <vector>

#include "geom/bounding_box.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

template <int Dim>
Box<Dim> control_box(const NurbsCurve<Dim>& c);
Box3 control_box(const NurbsSurface& s);

// One box per Bezier segment / patch, in the order of bezier_segments / bezier_patches.
template <int Dim>
std::vector<Box<Dim>> bezier_boxes(const NurbsCurve<Dim>& c);
std::vector<Box3> bezier_boxes(const NurbsSurface& s);

// The union of the Bezier boxes: a tight box of the whole entity.
template <int Dim>
Box<Dim> tight_box(const NurbsCurve<Dim>& c);
Box3 tight_box(const NurbsSurface& s);

// The box of the curve's own points (not of its control points): each coordinate's extremes,
// sampled on every Bezier piece and refined by golden-section search, to rounding.
template <int Dim>
Box<Dim> extent_box(const NurbsCurve<Dim>& c);

}  // namespace brep::geom
