#include "apps/model_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/text_format.hpp"

namespace brep::cli {

namespace {

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

[[noreturn]] void unsupported(const std::string& path, const std::string& ext) {
  const bool exchange = ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep";
  throw Error(ErrorCode::kUnsupported,
              fmt::format("{}: the '{}' format is not supported{} (supported: {})", path, ext,
                          exchange ? " yet: STEP, IGES and BREP exchange is issue 4 of the roadmap" : "",
                          model_formats()));
}

}  // namespace

const char* model_formats() { return ".btx (the engine's text format)"; }

Model load_model(const std::string& path, double tolerance) {
  const std::string ext = extension(path);
  if (ext == kTextFormatExtension) return load_text(path, tolerance);
  unsupported(path, ext);
}

void save_model(const std::string& path, const Model& model) {
  const std::string ext = extension(path);
  if (ext == kTextFormatExtension) return save_text(path, model);
  unsupported(path, ext);
}

}  // namespace brep::cli
