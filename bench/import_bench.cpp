// Import time of OCCT's sample files: OCCT's own read + transfer against the engine's whole
// import (the same read + transfer, for STEP and IGES in a child process that sends the shape
// back, then conversion to trimmed-NURBS patches with linked edges), single-threaded and on all
// cores, median of several runs; and, on all cores, the conversion alone after a read in this
// process, whose ratio is the conversion's overhead without the isolation's.
//   import_bench [--repeats R] FILE...

#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_harness.hpp"
#include "io_step/occt_shape.hpp"

using namespace brep;

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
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
  fmt::print("{:<36} {:>9} {:>16} {:>9} {:>16} {:>9} {:>16} {:>9}\n", "file", "OCCT ms", "engine 1 thread",
             "overhead", "engine all cores", "overhead", "in-process read", "overhead");
  for (const std::string& f : files) {
    io::ImportOptions one;
    one.threads = 1;
    const io::ImportOptions all;
    const auto c1 = bench::compare(
        f.substr(f.find_last_of('/') + 1), 1, [&] { io::import_model(f, one); },
        [&] { io::read_shape(f); }, repeats);
    const auto c2 = bench::compare(
        c1.name, 1, [&] { io::import_model(f, all); }, [&] { io::read_shape(f); },
        repeats);
    const auto c3 = bench::compare(
        c1.name, 1, [&] { io::shape_to_model(io::read_shape(f), f, all, nullptr); }, [&] { io::read_shape(f); },
        repeats);
    // Each overhead against the OCCT runs that alternated with it.
    fmt::print("{:<36} {:>9.1f} {:>16.1f} {:>8.0f}% {:>16.1f} {:>8.0f}% {:>16.1f} {:>8.0f}%\n", c1.name,
               c1.occt_ns / 1e6, c1.engine_ns / 1e6, 100.0 * (c1.engine_ns / c1.occt_ns - 1.0), c2.engine_ns / 1e6,
               100.0 * (c2.engine_ns / c2.occt_ns - 1.0), c3.engine_ns / 1e6, 100.0 * (c3.engine_ns / c3.occt_ns - 1.0));
  }
  return 0;
}
