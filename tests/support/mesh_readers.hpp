#pragma once
// Small readers for the mesh files the engine writes, so that tests can check that what was
// written is what was meant (triangles, shared vertices, normals).

#include <array>
#include <string>
#include <vector>

#include "geom/vec.hpp"

namespace brep::test {

struct ReadMesh {
  std::vector<geom::Vec3> positions;  // STL: three per triangle, unshared
  std::vector<std::array<int, 3>> triangles;
  std::vector<geom::Vec3> normals;    // OBJ's vn, glTF's NORMAL, STL's facet normals
};

ReadMesh read_stl(const std::string& path);  // binary or ASCII, by the content
ReadMesh read_obj(const std::string& path);
ReadMesh read_ply(const std::string& path);  // binary little-endian, double x y z, int lists
ReadMesh read_glb(const std::string& path);  // POSITION, NORMAL and indices of the first primitive

}  // namespace brep::test
