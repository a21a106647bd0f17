#pragma once
// A face of a solid: an untrimmed NURBS surface, the trimmed region of its domain as a 2D
// CSG tree, and whether the surface's own normal Su x Sv must be flipped to point out of
// the solid.

#include "brep/csg_tree.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep {

struct TrimmedPatch {
  geom::NurbsSurface surface;
  CsgTree2D region;
  bool reversed = false;  // outward normal = reversed ? -(Su x Sv) : Su x Sv

  // The unit normal pointing out of the solid.
  geom::Vec3 outward_normal(double u, double v) const {
    const geom::Vec3 n = surface.normal(u, v);
    return reversed ? geom::Vec3(-n) : n;
  }
  double orientation_sign() const { return reversed ? -1.0 : 1.0; }
};

// A parameter-space distance that corresponds to about `linear` in model space on this
// surface: linear divided by a bound of the surface's speed |Su|, |Sv| (from its net).
double parametric_tolerance(const geom::NurbsSurface& s, double linear);

}  // namespace brep
