#pragma once
// Reading and writing models by file extension: the formats the CLI knows today.

#include <string>

#include "brep/solid.hpp"

namespace brep::cli {

// Throws brep::Error naming the file: unknown extension, unreadable or malformed file.
Model load_model(const std::string& path, double tolerance);
void save_model(const std::string& path, const Model& model);
// The formats, for --help texts.
const char* model_formats();

}  // namespace brep::cli
