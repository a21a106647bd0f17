// PLY, binary little-endian: shared vertices as doubles and triangles as index lists, so that a
// reader sees the same closed mesh (positions are not rounded to floats).

#include <cstdint>
#include <ostream>

#include <fmt/format.h>

#include "tess/binary_output.hpp"
#include "tess/mesh_files.hpp"

namespace brep::tess {

void write_ply(std::ostream& out, const Mesh& mesh) {
  out << "ply\nformat binary_little_endian 1.0\ncomment written by brep\n";
  out << fmt::format("element vertex {}\nproperty double x\nproperty double y\nproperty double z\n", mesh.positions.size());
  out << fmt::format("element face {}\nproperty list uchar int vertex_indices\nend_header\n", mesh.triangles.size());
  for (const geom::Vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) put_little_endian(out, p[k]);
  }
  for (const auto& t : mesh.triangles) {
    put_little_endian(out, std::uint8_t{3});
    for (int v : t) put_little_endian(out, static_cast<std::int32_t>(v));
  }
}

}  // namespace brep::tess
