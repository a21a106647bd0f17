#include "base/budget.hpp"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep {

namespace {

// mallinfo2 walks malloc's free lists and locks each arena while it does: on a large
// fragmented heap one call takes milliseconds. A thread measures again only after 10 ms and
// after a hundred times its last measurement took, so the checks cost at most 1%.
constexpr auto kMeasureEvery = std::chrono::milliseconds(10);
constexpr int kMeasureDuty = 100;

std::string size_text(std::size_t bytes) {
  if (bytes < (std::size_t{1} << 20)) return fmt::format("{} bytes", bytes);
  return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20));
}

// Bytes of heap the process has in use now: small blocks plus mmapped large ones.
std::size_t heap_in_use() {
  const struct mallinfo2 m = ::mallinfo2();
  return m.uordblks + m.hblkhd;
}

}  // namespace

Budget Budget::of(double seconds, std::size_t bytes) {
  Budget b;
  if (seconds > 0.0 && std::isfinite(seconds)) {
    b.at_ = std::chrono::steady_clock::now() +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    b.seconds_ = seconds;
  }
  if (bytes > 0) {
    b.bytes_ = bytes;
    b.heap_at_start_ = heap_in_use();
  }
  return b;
}

void Budget::fail_time(std::string_view what) const {
  throw Error(ErrorCode::kNotConverged, fmt::format("{}: the time budget of {:g} s ran out", what, seconds_));
}

void Budget::check_memory(std::string_view what) const {
  thread_local std::chrono::steady_clock::time_point next_measurement{};
  const auto now = std::chrono::steady_clock::now();
  if (now < next_measurement) return;
  const std::size_t heap = heap_in_use();
  const auto done = std::chrono::steady_clock::now();
  next_measurement = done + std::max<std::chrono::steady_clock::duration>(kMeasureEvery, kMeasureDuty * (done - now));
  if (heap > heap_at_start_ && heap - heap_at_start_ > bytes_) {
    throw Error(ErrorCode::kNotConverged,
                fmt::format("{}: the memory budget of {} ran out (the heap grew by {})", what, size_text(bytes_),
                            size_text(heap - heap_at_start_)));
  }
}

}  // namespace brep
