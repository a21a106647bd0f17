#pragma once
// Two planes in one plane (faces of boxes standing on each other, touching, or overlapping)
// meet in a region or not at all, never along a curve. The general pair search cannot tell:
// flat pieces reach its contact floor at once, and where the overlap is smaller than its
// 3 x 3 samples see (a quarter of a face wide, at a corner) it traced a spurious tangent
// curve through the common region. Such pairs are recognised first.

#include <optional>

#include "geom/nurbs_surface.hpp"

namespace brep::ssi {

struct CoplanarPlanes {
  // The area the two untrimmed planes have in common (0 where they only touch along an edge
  // or at a corner).
  double common_area = 0.0;
};

// For two bilinear planes (2 x 2 nets whose corners each lie in one plane within `distance`)
// whose corners all lie within `distance` of each other's plane: how much they have in
// common; else nullopt (a pair for the general search).
std::optional<CoplanarPlanes> coplanar_planes(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                              double distance);

}  // namespace brep::ssi
