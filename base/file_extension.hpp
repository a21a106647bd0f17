#pragma once
// A file's extension, lower-cased with its dot (".step"), which is how formats are chosen.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace brep {

inline std::string lowercase_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace brep
