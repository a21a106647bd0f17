#pragma once
// The mesh of one trimmed patch: its boundary polylines (shared with the neighbouring faces)
// as constraints of a Delaunay triangulation of its domain, grid points inside where the
// surface curves, and refinement until every triangle is within the chord and angle
// tolerances of the exact surface.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "brep/trimmed_patch.hpp"

namespace brep::tess {

// A point of a domain polygon: its parameters and its shared mesh vertex.
struct BoundaryPoint {
  geom::Vec2 uv;
  int vertex = -1;
};

struct PatchMeshOptions {
  double chord_tolerance = 0.0;
  double angle_tolerance = 0.0;
  int max_vertices = 0;
};

struct PatchMesh {
  struct Vertex {
    int shared = -1;  // the boundary's mesh vertex, or -1 for a point inside the face
    geom::Vec2 uv;
    geom::Vec3 point;
    geom::Vec3 normal;  // of the surface (Su x Sv), not yet turned outward
  };
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise in the domain
  bool at_vertex_limit = false;
};

struct PatchMeshResult {
  std::optional<PatchMesh> mesh;
  // When the mesh is empty because domain segments of the polygons cross: the polygon points
  // (loop, index) at the ends of the crossing segments; their polylines need more points.
  std::vector<std::array<int, 2>> conflicts;
  std::string error;  // when the mesh is empty for another reason
};

// `loops` are closed (the last point connects to the first), the region on their left;
// `positions` are the shared mesh vertices' points.
PatchMeshResult mesh_patch(const TrimmedPatch& patch, const std::vector<std::vector<BoundaryPoint>>& loops,
                           const std::vector<geom::Vec3>& positions, const PatchMeshOptions& options);

}  // namespace brep::tess
