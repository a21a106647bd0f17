// STL: one facet per triangle with its geometric normal (binary: the 80-byte header, a count,
// 50 bytes per facet; ASCII: solid ... endsolid).

#include <cstdint>
#include <ostream>

#include <fmt/format.h>

#include "tess/binary_output.hpp"
#include "tess/mesh_files.hpp"

namespace brep::tess {

namespace {

geom::Vec3 facet_normal(const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  const geom::Vec3& a = mesh.positions[static_cast<std::size_t>(tri[0])];
  geom::Vec3 n = (mesh.positions[static_cast<std::size_t>(tri[1])] - a).cross(mesh.positions[static_cast<std::size_t>(tri[2])] - a);
  const double len = n.norm();
  return len > 0.0 ? geom::Vec3(n / len) : geom::Vec3::Zero();
}

}  // namespace

void write_stl(std::ostream& out, const Mesh& mesh, bool ascii) {
  if (ascii) {
    out << "solid brep\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const geom::Vec3 n = facet_normal(mesh, t);
      out << fmt::format(" facet normal {:.9g} {:.9g} {:.9g}\n  outer loop\n", n.x(), n.y(), n.z());
      for (int v : mesh.triangles[t]) {
        const geom::Vec3& p = mesh.positions[static_cast<std::size_t>(v)];
        out << fmt::format("   vertex {:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
      }
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid brep\n";
    return;
  }
  std::string header = "binary STL written by brep";
  header.resize(80, ' ');
  out.write(header.data(), 80);
  put_little_endian(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const geom::Vec3 n = facet_normal(mesh, t);
    for (int k = 0; k < 3; ++k) put_little_endian(out, static_cast<float>(n[k]));
    for (int v : mesh.triangles[t]) {
      const geom::Vec3& p = mesh.positions[static_cast<std::size_t>(v)];
      for (int k = 0; k < 3; ++k) put_little_endian(out, static_cast<float>(p[k]));
    }
    put_little_endian(out, std::uint16_t{0});
  }
}

}  // namespace brep::tess
