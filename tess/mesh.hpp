#pragma once
// An indexed triangle mesh of a model's boundary. Positions are shared: a vertex on an edge is
// one vertex for both faces, so the mesh of a closed solid is closed. Normals and parameters
// belong to the face a vertex is used by (a vertex on a sharp edge has one normal per face).

#include <array>
#include <vector>

#include "geom/bounding_box.hpp"
#include "geom/vec.hpp"

namespace brep::tess {

// One face's use of a mesh vertex: where it lies in that face's domain, and the face's exact
// outward normal there.
struct FaceVertex {
  int position = -1;
  int face = -1;
  geom::Vec2 uv = geom::Vec2::Zero();
  geom::Vec3 normal = geom::Vec3::Zero();
};

struct Mesh {
  std::vector<geom::Vec3> positions;
  std::vector<std::array<int, 3>> triangles;       // into positions, counter-clockwise seen from outside
  std::vector<FaceVertex> face_vertices;
  std::vector<std::array<int, 3>> triangle_corners;  // into face_vertices, matching triangles
  std::vector<int> triangle_faces;                   // the face (numbered over the model) of each triangle
  std::vector<int> face_solids;                      // the solid of each face; -1 for open shells

  int triangle_count() const { return static_cast<int>(triangles.size()); }
  int vertex_count() const { return static_cast<int>(positions.size()); }
  // Appends another mesh, renumbering its vertices and faces after this one's.
  void append(const Mesh& other);
  geom::Box3 bounds() const;
};

// Signed volume enclosed (divergence theorem; exact for the mesh, positive when outward).
double volume(const Mesh& mesh);
double area(const Mesh& mesh);

// Edge-use counts: a closed, consistently oriented 2-manifold has every undirected edge in
// exactly two triangles, once in each direction.
struct MeshTopology {
  int edges = 0;
  int boundary_edges = 0;      // in one triangle only
  int non_manifold_edges = 0;  // in more than two
  int misoriented_edges = 0;   // in two triangles that traverse it the same way
  int degenerate_triangles = 0;  // with a repeated vertex
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  bool oriented() const { return misoriented_edges == 0; }
};
MeshTopology topology(const Mesh& mesh);

}  // namespace brep::tess
