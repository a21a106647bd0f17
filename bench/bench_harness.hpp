#pragma once
// The shared timing harness of bench/: each contender runs the same work several times,
// alternating, and the medians are compared. Single-threaded unless a benchmark says so. Every
// benchmark keeps freed memory (brep::keep_freed_memory), as the CLI does.

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/memory_policy.hpp"

namespace brep::bench {

// Median wall time in nanoseconds of `work` over `repeats` runs.
inline double median_ns(const std::function<void()>& work, int repeats) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    work();
    const auto stop = std::chrono::steady_clock::now();
    times.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

struct Comparison {
  std::string name;
  double engine_ns;  // per item
  double occt_ns;    // per item
};

// Runs engine and OCCT alternately (so that both see the same machine state), `repeats`
// times each, and returns the per-item medians.
inline Comparison compare(const std::string& name, std::size_t items, const std::function<void()>& engine,
                          const std::function<void()>& occt, int repeats = 9) {
  std::vector<double> e, o;
  for (int r = 0; r < repeats; ++r) {
    e.push_back(median_ns(engine, 1));
    o.push_back(median_ns(occt, 1));
  }
  std::sort(e.begin(), e.end());
  std::sort(o.begin(), o.end());
  const double n = static_cast<double>(items);
  return {name, e[e.size() / 2] / n, o[o.size() / 2] / n};
}

inline void print_table(const std::vector<Comparison>& rows) {
  fmt::print("{:<44} {:>12} {:>12} {:>14}\n", "case", "engine ns", "OCCT ns", "OCCT/engine");
  for (const Comparison& c : rows) {
    fmt::print("{:<44} {:>12.1f} {:>12.1f} {:>13.2f}x\n", c.name, c.engine_ns, c.occt_ns, c.occt_ns / c.engine_ns);
  }
}

}  // namespace brep::bench
