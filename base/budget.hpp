#pragma once
// A time and memory budget for one operation: the caller sets it in the operation's options,
// the long loops inside (surface pair search, marching, subdivision, classification) check it
// and give up with a clear error instead of running on or exhausting the machine. Copied
// freely; a default Budget never runs out.
//
// Memory is the growth of the process's heap in use (malloc's own count) since the budget was
// made: other threads' allocations count too, so it is a guard against runaway growth, not an
// exact account of one operation.

#include <chrono>
#include <cstddef>
#include <optional>
#include <string_view>

namespace brep {

class Budget {
 public:
  Budget() = default;
  // `seconds` from now and `bytes` of heap growth from now; zero (or, for seconds, negative
  // or infinite) leaves that resource unlimited.
  static Budget of(double seconds, std::size_t bytes = 0);

  // Throws brep::Error (kNotConverged) saying which budget ran out during `what`. The heap is
  // measured at most every 10 ms per thread, so checks are cheap enough for inner loops.
  void check(std::string_view what) const {
    if (time_passed()) fail_time(what);
    if (bytes_ > 0) check_memory(what);
  }
  // The time part alone, without throwing (for code that stops another way: OCCT's break).
  bool time_passed() const { return at_ && std::chrono::steady_clock::now() >= *at_; }

 private:
  [[noreturn]] void fail_time(std::string_view what) const;
  void check_memory(std::string_view what) const;

  std::optional<std::chrono::steady_clock::time_point> at_;
  double seconds_ = 0.0;  // for the message
  std::size_t bytes_ = 0;
  std::size_t heap_at_start_ = 0;
};

}  // namespace brep
