#pragma once
// A time budget for one operation: the caller sets it in the operation's options, the long
// loops inside (surface pair search, marching, subdivision) check it and give up with a clear
// error instead of running on. Copied freely; a default Deadline never passes.

#include <chrono>
#include <optional>
#include <string_view>

namespace brep {

class Deadline {
 public:
  Deadline() = default;
  // `seconds` from now; zero, negative or infinite: never.
  static Deadline after(double seconds);

  bool passed() const { return at_ && std::chrono::steady_clock::now() >= *at_; }
  // Throws brep::Error (kNotConverged) saying that the budget ran out during `what`.
  void check(std::string_view what) const {
    if (passed()) fail(what);
  }

 private:
  [[noreturn]] void fail(std::string_view what) const;
  std::optional<std::chrono::steady_clock::time_point> at_;
  double budget_ = 0.0;  // seconds, for the message
};

}  // namespace brep
