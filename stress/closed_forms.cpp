#include "stress/closed_forms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brep::stress {

namespace {
constexpr double kPi = std::numbers::pi;
}

double ball_cap_volume(double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; }

double ball_lens_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) return 4.0 / 3.0 * kPi * std::pow(std::min(r1, r2), 3);
  // The two caps cut by the radical plane, at distance x from the first centre.
  const double x = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
  return ball_cap_volume(r1, r1 - x) + ball_cap_volume(r2, r2 - (d - x));
}

double disk_lens_area(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) return kPi * std::pow(std::min(r1, r2), 2);
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  // Each disk's circular segment: sector minus triangle.
  return r1 * r1 * (a1 - std::sin(2.0 * a1) / 2.0) + r2 * r2 * (a2 - std::sin(2.0 * a2) / 2.0);
}

double ball_in_cylinder_volume(double r, double a) {
  if (a >= r) return 4.0 / 3.0 * kPi * r * r * r;
  return 4.0 / 3.0 * kPi * (r * r * r - std::pow(r * r - a * a, 1.5));
}

double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

double grid_volume(const std::vector<AxisBox>& boxes, const std::function<bool(const geom::Vec3&)>& inside) {
  std::vector<double> ticks[3];
  for (const AxisBox& b : boxes) {
    for (int k = 0; k < 3; ++k) {
      ticks[k].push_back(b.lo[k]);
      ticks[k].push_back(b.hi[k]);
    }
  }
  for (std::vector<double>& t : ticks) {
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
  }
  double volume = 0.0;
  for (std::size_t i = 0; i + 1 < ticks[0].size(); ++i) {
    for (std::size_t j = 0; j + 1 < ticks[1].size(); ++j) {
      for (std::size_t k = 0; k + 1 < ticks[2].size(); ++k) {
        const geom::Vec3 lo(ticks[0][i], ticks[1][j], ticks[2][k]);
        const geom::Vec3 hi(ticks[0][i + 1], ticks[1][j + 1], ticks[2][k + 1]);
        if (inside((lo + hi) / 2.0)) volume += (hi - lo).prod();
      }
    }
  }
  return volume;
}

}  // namespace brep::stress
