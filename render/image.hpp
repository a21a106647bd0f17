#pragma once
// An 8-bit RGB picture and its PNG file (libpng; no time stamps, so the same picture gives the
// same bytes).

#include <cstdint>
#include <string>
#include <vector>

namespace brep::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row by row from the top, 3 bytes per pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3; }
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

// Written under a temporary name and renamed; throws brep::Error(kIo) naming the path.
void write_png(const std::string& path, const Image& image);
// Reads an 8-bit RGB PNG (what write_png writes), for tests and comparisons.
Image read_png(const std::string& path);

}  // namespace brep::render
