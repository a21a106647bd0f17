#pragma once
// Mesh files: STL (binary and ASCII), OBJ with normals, PLY, and binary glTF (.glb) for web
// viewers. Every writer goes through a temporary file and a rename: a failure leaves no
// half-written file.

#include <iosfwd>
#include <optional>
#include <string>

#include "tess/mesh.hpp"

namespace brep::tess {

enum class MeshFormat { kStlBinary, kStlAscii, kObj, kPly, kGlb };

struct MeshWriteOptions {
  bool ascii_stl = false;
  // The unit of the mesh's coordinates ("mm", "m", "inch", ...): glTF is in metres, so .glb
  // files are scaled by it; the other formats carry no unit and are written as they are.
  std::string length_unit = "mm";
};

// By extension: .stl .obj .ply .glb (any case); nullopt for anything else.
std::optional<MeshFormat> mesh_format_of(const std::string& path, const MeshWriteOptions& options = {});
// Throws brep::Error(kInvalidArgument) for an extension that is not a mesh format, and
// brep::Error(kIo) naming the path when it cannot be written.
void write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options = {});

void write_stl(std::ostream& out, const Mesh& mesh, bool ascii);
void write_obj(std::ostream& out, const Mesh& mesh);
void write_ply(std::ostream& out, const Mesh& mesh);
void write_glb(std::ostream& out, const Mesh& mesh, double metres_per_unit);

// Metres per unit for the units files carry; nullopt for an unknown unit.
std::optional<double> metres_per_unit(const std::string& unit);

}  // namespace brep::tess
