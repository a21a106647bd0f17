// Wavefront OBJ: shared positions (v), one normal per face use of a vertex (vn), and faces
// (f v//vn) grouped by the face they came from (g face_N).

#include <ostream>

#include <fmt/format.h>

#include "tess/mesh_files.hpp"

namespace brep::tess {

void write_obj(std::ostream& out, const Mesh& mesh) {
  out << fmt::format("# brep mesh: {} vertices, {} triangles\n", mesh.positions.size(), mesh.triangles.size());
  for (const geom::Vec3& p : mesh.positions) out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
  for (const FaceVertex& fv : mesh.face_vertices) {
    out << fmt::format("vn {:.9g} {:.9g} {:.9g}\n", fv.normal.x(), fv.normal.y(), fv.normal.z());
  }
  int face = -1;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.triangle_faces[t] != face) {
      face = mesh.triangle_faces[t];
      out << fmt::format("g face_{}\n", face);
    }
    const auto& v = mesh.triangles[t];
    const auto& c = mesh.triangle_corners[t];
    out << fmt::format("f {}//{} {}//{} {}//{}\n", v[0] + 1, c[0] + 1, v[1] + 1, c[1] + 1, v[2] + 1, c[2] + 1);
  }
}

}  // namespace brep::tess
