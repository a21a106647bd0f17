#pragma once
// Reading numbers and small integers off a fuzzer's bytes, so that targets building geometry
// from them stay short: past the end, zeros.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace brep::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  // Any double, NaN and infinities included: the engine must refuse them cleanly.
  double number() {
    double x = 0.0;
    std::uint8_t b[sizeof(double)] = {};
    for (std::size_t k = 0; k < sizeof(double); ++k) b[k] = byte();
    std::memcpy(&x, b, sizeof(double));
    return x;
  }
  // A number in [lo, hi] from two bytes (for shapes that should mostly be sane).
  double in(double lo, double hi) {
    const unsigned v = static_cast<unsigned>(byte()) << 8 | byte();
    return lo + (hi - lo) * v / 65535.0;
  }
  int small(int lo, int hi) { return lo + static_cast<int>(byte() % static_cast<unsigned>(hi - lo + 1)); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace brep::fuzz
