#pragma once
// Reading and writing models by file extension.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "brep/solid.hpp"
#include "tess/tessellate.hpp"

namespace brep::cli {

// Throws brep::Error naming the file: unknown extension, unreadable or malformed file.
// Exchange formats (with OCCT): faces that cannot be converted are an error, or with
// `skip_bad_faces` left out with a warning line each on `warnings`.
Model load_model(const std::string& path, double tolerance, bool skip_bad_faces = false,
                 std::ostream* warnings = nullptr);
struct SaveOptions {
  bool ap242 = false;  // STEP: AP242 instead of AP214
  // Mesh formats (.stl .obj .ply .glb): the model is tessellated with these.
  tess::TessOptions mesh;
  bool ascii_stl = false;
};
// From the --schema option's value (ap214 or ap242; absent: ap214); a UsageError otherwise.
SaveOptions save_options(const std::optional<std::string>& schema);
// Written under a temporary name and renamed: a failure leaves no half-written file.
void save_model(const std::string& path, const Model& model, const SaveOptions& options = {});
// 3D curves as STEP, IGES or BREP (by the extension), written like save_model.
void save_curves(const std::string& path, const std::vector<geom::NurbsCurve3>& curves, const std::string& length_unit,
                 const SaveOptions& options = {});
// tess::tessellate, its errors naming `path` (the file being written).
tess::Mesh mesh_of(const Model& model, const std::string& path, const tess::TessOptions& options,
                   tess::TessStats* stats = nullptr);
// The formats, for --help texts: models read and written, and meshes written.
const char* model_formats();
const char* mesh_formats();

}  // namespace brep::cli
