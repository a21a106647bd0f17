#include <csetjmp>
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <png.h>

#include "base/error.hpp"
#include "base/replace_file.hpp"
#include "render/image.hpp"

namespace brep::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void write_png(const std::string& path, const Image& image) {
  replace_file(path, [&](const std::string& temporary) {
    File file(std::fopen(temporary.c_str(), "wb"));
    if (!file) throw Error(ErrorCode::kIo, fmt::format("{}: cannot be opened for writing", path));
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, &info);
      throw Error(ErrorCode::kIo, fmt::format("{}: libpng could not start", path));
    }
    // libpng reports errors by longjmp: no C++ object with a destructor may live between here
    // and the end of the writing.
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw Error(ErrorCode::kIo, fmt::format("{}: writing the PNG failed", path));
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) png_write_row(png, image.at(0, y));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.get()) != 0) throw Error(ErrorCode::kIo, fmt::format("{}: writing failed (disk full?)", path));
  });
}

Image read_png(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(ErrorCode::kIo, fmt::format("{}: no such file", path));
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ErrorCode::kIo, fmt::format("{}: libpng could not start", path));
  }
  Image* result = new Image();  // owned below; a raw pointer survives the longjmp
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    delete result;
    throw Error(ErrorCode::kIo, fmt::format("{}: not a readable PNG", path));
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 8 || png_get_color_type(png, info) != PNG_COLOR_TYPE_RGB) {
    png_destroy_read_struct(&png, &info, nullptr);
    delete result;
    throw Error(ErrorCode::kIo, fmt::format("{}: not an 8-bit RGB PNG", path));
  }
  const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
  *result = Image(w, h);
  for (int y = 0; y < h; ++y) png_read_row(png, result->at(0, y), nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  Image out = std::move(*result);
  delete result;
  return out;
}

}  // namespace brep::render
