#pragma once
// Deterministic random draws for the stress generator. The bits come from splitmix64 and the
// doubles from its top 53 bits, so a (seed, index) pair gives the same case on every compiler
// and standard library (std::uniform_real_distribution does not promise that).

#include <cmath>
#include <cstdint>

#include "geom/vec.hpp"

namespace brep::stress::detail {

class Draw {
 public:
  Draw(std::uint64_t seed, std::uint64_t index) : state_(seed * 0x9E3779B97F4A7C15ull ^ (index + 0x632BE59BD9B4E019ull)) {
    for (int i = 0; i < 4; ++i) bits();
  }

  std::uint64_t bits() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  // Uniform in 0 .. n - 1.
  int pick(int n) { return static_cast<int>(bits() % static_cast<std::uint64_t>(n)); }
  bool coin() { return (bits() & 1u) != 0; }
  // 10^uniform(a, b).
  double log_uniform(double a, double b) { return std::pow(10.0, uniform(a, b)); }
  geom::Vec3 unit_vector() {
    for (;;) {  // rejection from the cube; the acceptance rate is above one half
      const geom::Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double n = v.norm();
      if (n > 0.1 && n <= 1.0) return v / n;
    }
  }
  geom::Vec3 in_ball(double radius) { return unit_vector() * radius * std::cbrt(uniform(0, 1)); }

 private:
  std::uint64_t state_;
};

}  // namespace brep::stress::detail
