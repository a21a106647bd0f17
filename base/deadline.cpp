#include "base/deadline.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep {

Deadline Deadline::after(double seconds) {
  Deadline d;
  if (seconds > 0.0 && std::isfinite(seconds)) {
    d.at_ = std::chrono::steady_clock::now() +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    d.budget_ = seconds;
  }
  return d;
}

void Deadline::fail(std::string_view what) const {
  throw Error(ErrorCode::kNotConverged, fmt::format("{}: the time budget of {:g} s ran out", what, budget_));
}

}  // namespace brep
