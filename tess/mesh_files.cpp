#include "tess/mesh_files.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <fmt/format.h>

#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "base/replace_file.hpp"

namespace brep::tess {

std::optional<MeshFormat> mesh_format_of(const std::string& path, const MeshWriteOptions& options) {
  const std::string ext = lowercase_extension(path);
  if (ext == ".stl") return options.ascii_stl ? MeshFormat::kStlAscii : MeshFormat::kStlBinary;
  if (ext == ".obj") return MeshFormat::kObj;
  if (ext == ".ply") return MeshFormat::kPly;
  if (ext == ".glb") return MeshFormat::kGlb;
  return std::nullopt;
}

std::optional<double> metres_per_unit(const std::string& unit) {
  std::string u = unit;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (u == "mm" || u == "millimetre" || u == "millimeter") return 1e-3;
  if (u == "cm" || u == "centimetre" || u == "centimeter") return 1e-2;
  if (u == "m" || u == "metre" || u == "meter") return 1.0;
  if (u == "km" || u == "kilometre" || u == "kilometer") return 1e3;
  if (u == "um" || u == "micron" || u == "micrometre" || u == "micrometer") return 1e-6;
  if (u == "inch" || u == "in") return 0.0254;
  if (u == "foot" || u == "ft" || u == "feet") return 0.3048;
  return std::nullopt;
}

void write_mesh(const std::string& path, const Mesh& mesh, const MeshWriteOptions& options) {
  const auto format = mesh_format_of(path, options);
  if (!format) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: not a mesh format (the extension must be .stl, .obj, .ply or .glb)", path));
  }
  double scale = 1.0;
  if (*format == MeshFormat::kGlb) {
    const auto m = metres_per_unit(options.length_unit);
    if (!m) throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: unknown length unit '{}' for glTF", path, options.length_unit));
    scale = *m;
  }
  replace_file(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw Error(ErrorCode::kIo, fmt::format("{}: cannot be opened for writing", path));
    switch (*format) {
      case MeshFormat::kStlBinary: write_stl(out, mesh, false); break;
      case MeshFormat::kStlAscii: write_stl(out, mesh, true); break;
      case MeshFormat::kObj: write_obj(out, mesh); break;
      case MeshFormat::kPly: write_ply(out, mesh); break;
      case MeshFormat::kGlb: write_glb(out, mesh, scale); break;
    }
    out.flush();
    if (!out) throw Error(ErrorCode::kIo, fmt::format("{}: writing failed (disk full?)", path));
  });
}

}  // namespace brep::tess
