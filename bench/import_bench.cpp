// Import time of OCCT's sample files: OCCT's own read + transfer against the engine's whole
// import (the same read + transfer, then conversion to trimmed-NURBS patches with linked
// edges), single-threaded, median of several runs. The ratio is the conversion's overhead.
//   import_bench [--repeats R] FILE...

#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_harness.hpp"
#include "io_step/occt_shape.hpp"

using namespace brep;

int main(int argc, char** argv) {
  int repeats = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::atoi(argv[++i]);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    fmt::print(stderr, "usage: import_bench [--repeats R] FILE...\n");
    return 2;
  }
  fmt::print("{:<44} {:>12} {:>12} {:>10}\n", "file", "OCCT ms", "engine ms", "overhead");
  for (const std::string& f : files) {
    const auto c = bench::compare(
        f.substr(f.find_last_of('/') + 1), 1,
        [&] { io::shape_to_model(io::read_shape(f), f, {}, nullptr); },
        [&] { io::read_shape(f); }, repeats);
    fmt::print("{:<44} {:>12.1f} {:>12.1f} {:>9.0f}%\n", c.name, c.occt_ns / 1e6, c.engine_ns / 1e6,
               100.0 * (c.engine_ns / c.occt_ns - 1.0));
  }
  return 0;
}
