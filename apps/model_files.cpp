#include "apps/model_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "tess/mesh_files.hpp"
#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "brep/text_format.hpp"
#if BREP_WITH_OCCT
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#endif

namespace brep::cli {

namespace {

[[noreturn]] void unsupported(const std::string& path, const std::string& ext) {
  const bool exchange = ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep";
  throw Error(ErrorCode::kUnsupported,
              fmt::format("{}: the '{}' format is not supported{} (supported: {})", path, ext,
                          exchange ? " by this build (it was built without OCCT)" : "",
                          fmt::format("{}; meshes {}", model_formats(), mesh_formats())));
}

}  // namespace

const char* model_formats() {
#if BREP_WITH_OCCT
  return ".btx (the engine's text format), .step .stp (AP214 or AP242), .iges .igs, .brep (OCCT's)";
#else
  return ".btx (the engine's text format)";
#endif
}

Model load_model(const std::string& path, double tolerance, bool skip_bad_faces, std::ostream* warnings) {
  const std::string ext = lowercase_extension(path);
  if (ext == kTextFormatExtension) {
    Model m = load_text(path, tolerance);
    m.tolerance = tolerance;
    return m;
  }
#if BREP_WITH_OCCT
  if (io::is_exchange_format(path)) {
    io::ImportReport report;
    Model m = io::import_model(path, {tolerance, skip_bad_faces}, &report);
    if (warnings) {
      for (const std::string& line : report.skipped_faces) *warnings << "warning: skipped " << line << "\n";
    }
    return m;
  }
#endif
  (void)skip_bad_faces;
  (void)warnings;
  unsupported(path, ext);
}

SaveOptions save_options(const std::optional<std::string>& schema) {
  if (!schema || *schema == "ap214" || *schema == "AP214") return {};
  if (*schema == "ap242" || *schema == "AP242") {
    SaveOptions options;
    options.ap242 = true;
    return options;
  }
  throw UsageError(fmt::format("option '--schema' must be ap214 or ap242, not '{}'", *schema));
}

const char* mesh_formats() { return ".stl (binary, or ASCII with --ascii), .obj, .ply, .glb (binary glTF)"; }

tess::Mesh mesh_of(const Model& model, const std::string& path, const tess::TessOptions& options,
                   tess::TessStats* stats) {
  try {
    return tess::tessellate(model, options, stats);
  } catch (const Error& e) {
    throw Error(e.code(), fmt::format("{}: cannot be meshed: {}", path, e.what()));
  }
}

void save_model(const std::string& path, const Model& model, const SaveOptions& options) {
  const std::string ext = lowercase_extension(path);
  if (tess::mesh_format_of(path)) {
    return tess::write_mesh(path, mesh_of(model, path, options.mesh), {options.ascii_stl, model.length_unit});
  }
  if (ext == kTextFormatExtension) return save_text(path, model);
#if BREP_WITH_OCCT
  if (io::is_export_format(path)) {
    return io::export_model(path, model, {options.ap242 ? io::StepSchema::kAp242 : io::StepSchema::kAp214});
  }
#endif
  (void)options;
  unsupported(path, ext);
}

void save_curves(const std::string& path, const std::vector<geom::NurbsCurve3>& curves, const std::string& length_unit,
                 const SaveOptions& options) {
#if BREP_WITH_OCCT
  if (io::is_export_format(path)) {
    return io::export_curves(path, curves, {options.ap242 ? io::StepSchema::kAp242 : io::StepSchema::kAp214},
                             length_unit);
  }
#endif
  (void)curves;
  (void)length_unit;
  (void)options;
  throw Error(ErrorCode::kIo, fmt::format("{}: curves are written as STEP, IGES or BREP{}", path,
                                          BREP_WITH_OCCT ? "" : " (this build has no OpenCASCADE)"));
}

}  // namespace brep::cli
