#pragma once
// Little-endian binary fields for the mesh writers (STL, PLY and glTF are little-endian).

#include <bit>
#include <cstring>
#include <ostream>

namespace brep::tess {

template <typename T>
void put_little_endian(std::ostream& out, T value) {
  static_assert(std::endian::native == std::endian::little, "the mesh writers assume a little-endian machine");
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.write(bytes, sizeof(T));
}

}  // namespace brep::tess
