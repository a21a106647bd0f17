#pragma once
// Tessellation of trimmed patches into watertight meshes, after the seed's section 4 (grid the
// surface adaptively, polygonise the trims, merge them, triangulate the domain polygons) with
// separate tolerances for the trims and the surface, independent of the parametrisation.

#include "brep/solid.hpp"
#include "tess/mesh.hpp"

namespace brep::tess {

struct TessOptions {
  // Largest distance between the mesh and the exact surface, in model units; <= 0 picks
  // 1e-3 of the model's bounding-box diagonal.
  double chord_tolerance = 0.0;
  // Largest angle in radians between the exact normals at the corners of a triangle, and at
  // the ends of a segment of an edge's polyline. Corners closer than a tenth of the chord
  // tolerance are not refined apart (as OCCT's minimum size), nor is a singular point's
  // normal (a pole, an apex) compared: what turns faster there is a crease or a singularity.
  double angle_tolerance = 0.3490658503988659;  // 20 degrees
  // A face whose refinement reaches this many vertices stops refining (and reports it).
  int max_face_vertices = 2'000'000;
  // Threads for the patches (0: all cores, 1: run on the calling thread).
  int threads = 0;
};

struct TessStats {
  int faces = 0;
  int faces_at_vertex_limit = 0;  // faces whose refinement stopped at max_face_vertices
  int boundary_retries = 0;       // edge polylines refined again because trims crossed in a domain
  double chord_tolerance = 0.0;   // the tolerance used
};

// One mesh for all solids and open shells of the model (open shells give open meshes).
// Throws brep::Error naming the face when a face's domain cannot be triangulated.
Mesh tessellate(const Model& model, const TessOptions& options = {}, TessStats* stats = nullptr);
Mesh tessellate(const Solid& solid, const TessOptions& options, TessStats* stats = nullptr);

// The tolerance options.chord_tolerance resolves to for a model.
double chord_tolerance_for(const Model& model, const TessOptions& options);

}  // namespace brep::tess
