#pragma once
// How far a mesh strays from the exact surfaces it approximates: the achieved chordal
// deviation, measured the same way for any mesh that keeps each corner's face parameters
// (this engine's, or OCCT's with its UV nodes), so that tolerances compare honestly.

#include <vector>

#include "brep/solid.hpp"
#include "tess/mesh.hpp"

namespace brep::tess {

struct Deviation {
  double max = 0.0;
  double mean = 0.0;
  long samples = 0;
  int worst_triangle = -1;
};

// The distance from seven points of each triangle (centroid, side midpoints, and the points
// halfway between the centroid and the corners) to its face's surface, by Newton from the interpolated
// parameters. `faces[f]` is the surface of face f of the mesh.
Deviation deviation(const Mesh& mesh, const std::vector<const geom::NurbsSurface*>& faces);
// The faces numbered as tessellate(model) numbers them: solids' patches, then open shells'.
std::vector<const geom::NurbsSurface*> face_surfaces(const Model& model);

}  // namespace brep::tess
