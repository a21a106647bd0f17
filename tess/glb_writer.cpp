// Binary glTF 2.0 (.glb): one mesh primitive whose vertices are the face uses of the mesh
// vertices (a vertex on a sharp edge needs one normal per face), positions in metres.

#include <cstdint>
#include <ostream>
#include <string>

#include <fmt/format.h>

#include "tess/binary_output.hpp"
#include "tess/mesh_files.hpp"

namespace brep::tess {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

}  // namespace

void write_glb(std::ostream& out, const Mesh& mesh, double metres_per_unit) {
  const std::size_t n = mesh.face_vertices.size();
  const std::size_t vec_bytes = n * 3 * sizeof(float);
  const std::size_t index_bytes = mesh.triangles.size() * 3 * sizeof(std::uint32_t);
  geom::Box3 box;
  for (const FaceVertex& fv : mesh.face_vertices) {
    box.extend(mesh.positions[static_cast<std::size_t>(fv.position)] * metres_per_unit);
  }
  if (box.is_empty()) box.extend(geom::Vec3::Zero());
  std::string json = fmt::format(
      R"({{"asset":{{"version":"2.0","generator":"brep"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],)"
      R"("meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1}},"indices":2,"mode":4}}]}}],)"
      R"("buffers":[{{"byteLength":{}}}],)"
      R"("bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{},"target":{}}},)"
      R"({{"buffer":0,"byteOffset":{},"byteLength":{},"target":{}}},)"
      R"({{"buffer":0,"byteOffset":{},"byteLength":{},"target":{}}}],)"
      R"("accessors":[{{"bufferView":0,"componentType":{},"count":{},"type":"VEC3","min":[{:.9g},{:.9g},{:.9g}],"max":[{:.9g},{:.9g},{:.9g}]}},)"
      R"({{"bufferView":1,"componentType":{},"count":{},"type":"VEC3"}},)"
      R"({{"bufferView":2,"componentType":{},"count":{},"type":"SCALAR"}}]}})",
      2 * vec_bytes + index_bytes, vec_bytes, kArrayBuffer, vec_bytes, vec_bytes, kArrayBuffer, 2 * vec_bytes,
      index_bytes, kElementArrayBuffer, kFloat, n, box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(),
      box.max.z(), kFloat, n, kUnsignedInt, mesh.triangles.size() * 3);
  while (json.size() % 4 != 0) json.push_back(' ');
  const std::size_t bin_bytes = 2 * vec_bytes + index_bytes;  // a multiple of 4 already
  put_little_endian(out, kMagic);
  put_little_endian(out, std::uint32_t{2});
  put_little_endian(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin_bytes));
  put_little_endian(out, static_cast<std::uint32_t>(json.size()));
  put_little_endian(out, kJsonChunk);
  out.write(json.data(), static_cast<std::streamsize>(json.size()));
  put_little_endian(out, static_cast<std::uint32_t>(bin_bytes));
  put_little_endian(out, kBinChunk);
  for (const FaceVertex& fv : mesh.face_vertices) {
    const geom::Vec3 p = mesh.positions[static_cast<std::size_t>(fv.position)] * metres_per_unit;
    for (int k = 0; k < 3; ++k) put_little_endian(out, static_cast<float>(p[k]));
  }
  for (const FaceVertex& fv : mesh.face_vertices) {
    for (int k = 0; k < 3; ++k) put_little_endian(out, static_cast<float>(fv.normal[k]));
  }
  for (const auto& c : mesh.triangle_corners) {
    for (int k : c) put_little_endian(out, static_cast<std::uint32_t>(k));
  }
}

}  // namespace brep::tess
