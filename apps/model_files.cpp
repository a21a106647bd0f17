#include "apps/model_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "brep/text_format.hpp"
#if BREP_WITH_OCCT
#include "io_step/import.hpp"
#endif

namespace brep::cli {

namespace {

[[noreturn]] void unsupported(const std::string& path, const std::string& ext) {
  const bool exchange = ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep";
  throw Error(ErrorCode::kUnsupported,
              fmt::format("{}: the '{}' format is not supported{} (supported: {})", path, ext,
                          exchange ? " here (reading needs the OCCT build; writing arrives with issue 4)" : "",
                          model_formats()));
}

}  // namespace

const char* model_formats() {
#if BREP_WITH_OCCT
  return ".btx (the engine's text format); reading also .step .stp .iges .igs .brep";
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

void save_model(const std::string& path, const Model& model) {
  const std::string ext = lowercase_extension(path);
  if (ext == kTextFormatExtension) return save_text(path, model);
  unsupported(path, ext);
}

}  // namespace brep::cli
