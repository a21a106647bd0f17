#pragma once
// The boundary of a solid's faces discretised once: every edge becomes one polyline of shared
// mesh vertices, and each trim segment that uses the edge gets the parameters of those
// vertices on its own curve. Both faces of an edge then triangulate against the same vertices,
// which is what makes the mesh watertight. Degenerate edges (poles) are many parameters of one
// vertex.

#include <map>
#include <vector>

#include "brep/solid.hpp"

namespace brep::tess {

// One trim segment's share of the boundary: parameters on its curve, in its own direction,
// and the mesh vertex at each.
struct SegmentPolyline {
  std::vector<double> params;
  std::vector<int> vertices;
};

struct PolylineOptions {
  double chord_tolerance = 0.0;
  double angle_tolerance = 0.0;
  // Edge groups whose trims crossed in a domain: each level divides both tolerances of that
  // group by 4 and 2.
  std::map<int, int> refine_level;
  int threads = 0;
};

struct SolidBoundary {
  std::vector<geom::Vec3> positions;  // mesh vertices on the boundary
  // polylines[patch][loop][segment]
  std::vector<std::vector<std::vector<SegmentPolyline>>> polylines;
  // The edge group (an edge of the solid, or a segment without one) of each segment use.
  std::map<SegmentUse, int> group_of;
};

SolidBoundary discretize_boundary(const Solid& solid, const PolylineOptions& options);

}  // namespace brep::tess
