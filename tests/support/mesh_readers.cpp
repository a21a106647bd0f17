#include "tests/support/mesh_readers.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace brep::test {

namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T>
T at(const std::string& bytes, std::size_t offset) {
  if (offset + sizeof(T) > bytes.size()) throw std::runtime_error("truncated file");
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

// The integer after "key": in a JSON text, from position `from`.
long json_number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::size_t k = json.find("\"" + key + "\":", from);
  if (k == std::string::npos) throw std::runtime_error("no " + key + " in the glTF JSON");
  return std::stol(json.substr(k + key.size() + 3));
}

}  // namespace

ReadMesh read_stl(const std::string& path) {
  const std::string bytes = contents(path);
  ReadMesh mesh;
  const bool ascii = bytes.rfind("solid", 0) == 0 && bytes.find("facet") != std::string::npos;
  if (ascii) {
    std::istringstream in(bytes);
    std::string word;
    while (in >> word) {
      if (word == "normal") {
        geom::Vec3 n;
        in >> n.x() >> n.y() >> n.z();
        mesh.normals.push_back(n);
      } else if (word == "vertex") {
        geom::Vec3 p;
        in >> p.x() >> p.y() >> p.z();
        mesh.positions.push_back(p);
        if (mesh.positions.size() % 3 == 0) {
          const int i = static_cast<int>(mesh.positions.size()) - 3;
          mesh.triangles.push_back({i, i + 1, i + 2});
        }
      }
    }
    return mesh;
  }
  const auto count = at<std::uint32_t>(bytes, 80);
  if (bytes.size() != 84 + 50 * static_cast<std::size_t>(count)) throw std::runtime_error("binary STL of the wrong size");
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t base = 84 + 50 * static_cast<std::size_t>(t);
    mesh.normals.emplace_back(at<float>(bytes, base), at<float>(bytes, base + 4), at<float>(bytes, base + 8));
    for (int v = 0; v < 3; ++v) {
      const std::size_t o = base + 12 + 12 * static_cast<std::size_t>(v);
      mesh.positions.emplace_back(at<float>(bytes, o), at<float>(bytes, o + 4), at<float>(bytes, o + 8));
    }
    const int i = static_cast<int>(3 * t);
    mesh.triangles.push_back({i, i + 1, i + 2});
  }
  return mesh;
}

ReadMesh read_obj(const std::string& path) {
  std::istringstream in(contents(path));
  ReadMesh mesh;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "v" || tag == "vn") {
      geom::Vec3 p;
      l >> p.x() >> p.y() >> p.z();
      (tag == "v" ? mesh.positions : mesh.normals).push_back(p);
    } else if (tag == "f") {
      std::array<int, 3> t{};
      for (int& i : t) {
        std::string corner;
        l >> corner;
        i = std::stoi(corner) - 1;
      }
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

ReadMesh read_ply(const std::string& path) {
  const std::string bytes = contents(path);
  const std::size_t end = bytes.find("end_header\n");
  if (end == std::string::npos) throw std::runtime_error("no PLY header");
  const std::string header = bytes.substr(0, end);
  const long vertices = std::stol(header.substr(header.find("element vertex ") + 15));
  const long faces = std::stol(header.substr(header.find("element face ") + 13));
  ReadMesh mesh;
  std::size_t o = end + 11;
  for (long v = 0; v < vertices; ++v, o += 24) {
    mesh.positions.emplace_back(at<double>(bytes, o), at<double>(bytes, o + 8), at<double>(bytes, o + 16));
  }
  for (long f = 0; f < faces; ++f) {
    if (at<std::uint8_t>(bytes, o) != 3) throw std::runtime_error("a PLY face that is not a triangle");
    mesh.triangles.push_back({at<std::int32_t>(bytes, o + 1), at<std::int32_t>(bytes, o + 5), at<std::int32_t>(bytes, o + 9)});
    o += 13;
  }
  if (o != bytes.size()) throw std::runtime_error("PLY of the wrong size");
  return mesh;
}

ReadMesh read_glb(const std::string& path) {
  const std::string bytes = contents(path);
  if (at<std::uint32_t>(bytes, 0) != 0x46546C67 || at<std::uint32_t>(bytes, 4) != 2) throw std::runtime_error("not glTF 2");
  if (at<std::uint32_t>(bytes, 8) != bytes.size()) throw std::runtime_error("glTF length disagrees with the file");
  const auto json_length = at<std::uint32_t>(bytes, 12);
  const std::string json = bytes.substr(20, json_length);
  const std::size_t bin = 20 + json_length;
  if (at<std::uint32_t>(bytes, bin + 4) != 0x004E4942) throw std::runtime_error("no BIN chunk");
  const std::size_t data = bin + 8;
  const std::size_t views = json.find("\"bufferViews\"");
  const std::size_t accessors = json.find("\"accessors\"");
  const long vertex_count = json_number(json, "count", accessors);
  const long index_count = json_number(json, "count", json.find("\"bufferView\":2", accessors));
  // The second and third buffer views hold the normals and the indices.
  const std::size_t second_view = json.find("\"byteOffset\"", json.find("\"byteOffset\"", views) + 1);
  const long normal_offset = json_number(json, "byteOffset", second_view);
  const long index_offset = json_number(json, "byteOffset", json.find("\"byteOffset\"", second_view + 1));
  ReadMesh mesh;
  for (long v = 0; v < vertex_count; ++v) {
    const std::size_t p = data + 12 * static_cast<std::size_t>(v);
    const std::size_t n = data + static_cast<std::size_t>(normal_offset) + 12 * static_cast<std::size_t>(v);
    mesh.positions.emplace_back(at<float>(bytes, p), at<float>(bytes, p + 4), at<float>(bytes, p + 8));
    mesh.normals.emplace_back(at<float>(bytes, n), at<float>(bytes, n + 4), at<float>(bytes, n + 8));
  }
  for (long t = 0; t < index_count / 3; ++t) {
    const std::size_t o = data + static_cast<std::size_t>(index_offset) + 12 * static_cast<std::size_t>(t);
    mesh.triangles.push_back({static_cast<int>(at<std::uint32_t>(bytes, o)), static_cast<int>(at<std::uint32_t>(bytes, o + 4)),
                              static_cast<int>(at<std::uint32_t>(bytes, o + 8))});
  }
  return mesh;
}

}  // namespace brep::test
