// STEP and IGES import (through OCCT) from arbitrary bytes: a model or a brep::Error naming the
// file, never a crash. The bytes go to a temporary file (OCCT reads files); the first byte picks
// the format.
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include "base/error.hpp"
#include "io_step/import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path = "/tmp/brep_fuzz_" + std::to_string(getpid()) + (data[0] % 2 ? ".iges" : ".step");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    (void)brep::io::import_model(path);
  } catch (const brep::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
