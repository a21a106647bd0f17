#pragma once
// Dense-sampling comparisons of two parametrisations that should trace the same shape.

#include <functional>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::test {

// Largest |a(u) - b(map(u))| over `samples` parameters spread over a's domain (ends
// included); map defaults to the identity.
template <int Dim>
double max_curve_difference(const geom::NurbsCurve<Dim>& a, const geom::NurbsCurve<Dim>& b, int samples = 1001,
                            const std::function<double(double)>& map = {});

double max_surface_difference(const geom::NurbsSurface& a, const geom::NurbsSurface& b, int samples = 101,
                              const std::function<geom::Vec2(geom::Vec2)>& map = {});

// Diagonal of the control net's box: the scale that relative tolerances refer to.
template <int Dim>
double net_size(const geom::NurbsCurve<Dim>& c);
double net_size(const geom::NurbsSurface& s);

}  // namespace brep::test
