#pragma once
// The point of a trim curve whose image on its surface is nearest a point in space.

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep {

struct TrimPoint {
  double t = 0.0;  // the curve's parameter
  geom::Vec2 uv = geom::Vec2::Zero();
  double distance = 0.0;  // from the image S(uv) to the point
};

// Samples, then golden section around the best one (trims are short pieces between vertices:
// one minimum where it matters).
TrimPoint nearest_on_trim(const geom::NurbsSurface& s, const geom::NurbsCurve2& c, const geom::Vec3& x);

}  // namespace brep
