#include "tess/mesh.hpp"

#include <algorithm>
#include <tuple>

namespace brep::tess {

void Mesh::append(const Mesh& other) {
  const int position_offset = vertex_count();
  const int corner_offset = static_cast<int>(face_vertices.size());
  const int face_offset = static_cast<int>(face_solids.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  for (const auto& t : other.triangles) {
    triangles.push_back({t[0] + position_offset, t[1] + position_offset, t[2] + position_offset});
  }
  for (FaceVertex fv : other.face_vertices) {
    fv.position += position_offset;
    fv.face += face_offset;
    face_vertices.push_back(fv);
  }
  for (const auto& c : other.triangle_corners) {
    triangle_corners.push_back({c[0] + corner_offset, c[1] + corner_offset, c[2] + corner_offset});
  }
  for (int f : other.triangle_faces) triangle_faces.push_back(f + face_offset);
  face_solids.insert(face_solids.end(), other.face_solids.begin(), other.face_solids.end());
}

geom::Box3 Mesh::bounds() const {
  geom::Box3 box;
  for (const auto& p : positions) box.extend(p);
  return box;
}

double volume(const Mesh& mesh) {
  // Relative to the box's centre: smaller terms, less cancellation.
  const geom::Vec3 o = mesh.bounds().is_empty() ? geom::Vec3::Zero() : mesh.bounds().center();
  double sum = 0.0;
  for (const auto& t : mesh.triangles) {
    const geom::Vec3 a = mesh.positions[static_cast<std::size_t>(t[0])] - o;
    const geom::Vec3 b = mesh.positions[static_cast<std::size_t>(t[1])] - o;
    const geom::Vec3 c = mesh.positions[static_cast<std::size_t>(t[2])] - o;
    sum += a.dot(b.cross(c));
  }
  return sum / 6.0;
}

double area(const Mesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles) {
    const geom::Vec3& a = mesh.positions[static_cast<std::size_t>(t[0])];
    sum += (mesh.positions[static_cast<std::size_t>(t[1])] - a)
               .cross(mesh.positions[static_cast<std::size_t>(t[2])] - a)
               .norm();
  }
  return 0.5 * sum;
}

MeshTopology topology(const Mesh& mesh) {
  // (low, high, +1 when traversed low -> high) for every triangle side, sorted.
  std::vector<std::tuple<int, int, int>> sides;
  sides.reserve(mesh.triangles.size() * 3);
  MeshTopology result;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++result.degenerate_triangles;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      const int a = t[static_cast<std::size_t>(i)];
      const int b = t[static_cast<std::size_t>((i + 1) % 3)];
      sides.emplace_back(std::min(a, b), std::max(a, b), a < b ? 1 : -1);
    }
  }
  std::sort(sides.begin(), sides.end());
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    int balance = 0;
    while (j < sides.size() && std::get<0>(sides[j]) == std::get<0>(sides[i]) &&
           std::get<1>(sides[j]) == std::get<1>(sides[i])) {
      balance += std::get<2>(sides[j]);
      ++j;
    }
    const std::size_t uses = j - i;
    ++result.edges;
    if (uses == 1) ++result.boundary_edges;
    if (uses > 2) ++result.non_manifold_edges;
    if (uses == 2 && balance != 0) ++result.misoriented_edges;
    i = j;
  }
  return result;
}

}  // namespace brep::tess
