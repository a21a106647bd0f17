#pragma once
// Degree elevation: the same shape with a higher degree and the same continuity at every knot.

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

// Raises the degree by `times` (>= 0); each distinct interior knot gains `times` in
// multiplicity so the continuity is kept. Throws brep::Error past kMaxDegree.
template <int Dim>
NurbsCurve<Dim> elevate_degree(const NurbsCurve<Dim>& c, int times = 1);

NurbsSurface elevate_degree(const NurbsSurface& s, Direction d, int times = 1);

}  // namespace brep::geom
