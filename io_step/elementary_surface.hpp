#pragma once
// INTERNAL to io_step/: OCCT's cylinders, cones, spheres and tori as the engine's exact
// rational NURBS over a parameter rectangle, built directly (OCCT's NURBS conversion of a
// face re-fits every pcurve by projection, which made import 20-50 times slower than
// reading the file). OCCT's angular parameters are not the NURBS ones: `u` and `v` map them,
// exactly, and agree with them at the rectangle's corners.

#include <optional>

#include <Geom_Surface.hxx>

#include "geom/coordinate_map.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::io {

struct ElementarySurface {
  geom::NurbsSurface surface;
  geom::CoordinateMap u, v;
  double period_u = 0.0, period_v = 0.0;  // of OCCT's parameters; 0 where not periodic
};

// The parameter range [a, b] a face uses along a direction of its surface, as the patch's
// domain: a periodic direction used over (nearly) a whole period stays whole, otherwise it is
// cut at most a period long; a bounded direction is clipped to [lo, hi].
void face_range(double period, double lo, double hi, double& a, double& b);

// The surface over [u0, u1] x [v0, v1] (OCCT's parameters, clipped by face_range), or nothing
// for another kind of surface or one the construction does not cover (a cone across its apex,
// a piece of a torus whose tube reaches across the axis).
std::optional<ElementarySurface> elementary_surface(const Handle(Geom_Surface)& s, double u0, double u1, double v0,
                                                    double v1);

}  // namespace brep::io
