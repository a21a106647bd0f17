#pragma once
// Independent tasks on the threads there are (tbb::parallel_invoke), with their errors kept in
// order: when several fail, the first task's error (in the order given) is the one rethrown,
// whichever thread failed first, so that what a caller is told does not depend on the timing
// (two bad faces: face 0's error).

#include <array>
#include <exception>
#include <utility>

#include <tbb/parallel_invoke.h>

namespace brep::connect {

namespace detail {

template <std::size_t... I, class... Tasks>
void run_in_parallel(std::index_sequence<I...>, Tasks&... tasks) {
  std::array<std::exception_ptr, sizeof...(Tasks)> failed;
  tbb::parallel_invoke([&] {
    try {
      tasks();
    } catch (...) {
      failed[I] = std::current_exception();
    }
  }...);
  for (const std::exception_ptr& e : failed) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace detail

// Two or more tasks.
template <class... Tasks>
void run_in_parallel(Tasks&&... tasks) {
  static_assert(sizeof...(Tasks) >= 2, "run_in_parallel: two tasks or more");
  detail::run_in_parallel(std::index_sequence_for<Tasks...>{}, tasks...);
}

}  // namespace brep::connect
