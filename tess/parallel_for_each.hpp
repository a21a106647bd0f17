#pragma once
// f(0) ... f(n - 1) in parallel (TBB) over `threads` threads (0: all cores, 1: the calling
// thread alone). Each index writes only its own results, so the outcome is the same whatever
// the threads.

#include <cstddef>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace brep::tess {

template <typename F>
void parallel_for_each(std::size_t n, int threads, const F& f) {
  const auto run = [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) f(i);
  };
  if (threads == 1) {
    run(tbb::blocked_range<std::size_t>(0, n));
    return;
  }
  std::optional<tbb::global_control> limit;
  if (threads > 1) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), run);
}

}  // namespace brep::tess
