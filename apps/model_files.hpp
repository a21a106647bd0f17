#pragma once
// Reading and writing models by file extension: the formats the CLI knows today.

#include <iosfwd>
#include <string>

#include "brep/solid.hpp"

namespace brep::cli {

// Throws brep::Error naming the file: unknown extension, unreadable or malformed file.
// Exchange formats (with OCCT): faces that cannot be converted are an error, or with
// `skip_bad_faces` left out with a warning line each on `warnings`.
Model load_model(const std::string& path, double tolerance, bool skip_bad_faces = false,
                 std::ostream* warnings = nullptr);
void save_model(const std::string& path, const Model& model);
// The formats, for --help texts.
const char* model_formats();

}  // namespace brep::cli
