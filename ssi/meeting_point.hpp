#pragma once
// Where an intersection curve of two surfaces ends on an edge: the common point of three
// surfaces (A, B and the face across the edge), or of A, B and a curve in A's domain. Solved
// on the exact surfaces, so that it is as good as the surfaces meet at a sound angle, not as
// good as the fitted pcurves cross: where the curve crosses the edge at a shallow angle (the
// walls of parallel cylinders overlapping by a hair) the pcurves' crossing slides along the
// edge by their fit error over the angle's sine, and the two faces that meet at the vertex
// would put it in two places.

#include <optional>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"
#include "ssi/ssi.hpp"

namespace brep::ssi {

// The point on A, B and C nearest `near` (a point of the A/B intersection): Newton on A = B
// with C's tangent plane at the current point's foot as the fourth equation, until the point
// lies on C within the point tolerance. Nothing when it does not converge (C tangent to the
// curve there).
std::optional<SsiPoint> meet_surface(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                     const geom::NurbsSurface& c, const SsiPoint& near,
                                     const SsiOptions& options = {});

// The point on A and B whose A parameters lie on `on_a` (a trim of A), nearest `near`.
std::optional<SsiPoint> meet_curve_on_a(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                        const geom::NurbsCurve2& on_a, const SsiPoint& near,
                                        const SsiOptions& options = {});

}  // namespace brep::ssi
