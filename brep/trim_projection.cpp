#include "brep/trim_projection.hpp"

#include <algorithm>
#include <cmath>

namespace brep {

TrimPoint nearest_on_trim(const geom::NurbsSurface& s, const geom::NurbsCurve2& c, const geom::Vec3& x) {
  auto dist = [&](double t) {
    const geom::Vec2 uv = c.evaluate(t);
    return (s.evaluate(uv[0], uv[1]) - x).norm();
  };
  const double a = c.first_param(), b = c.last_param();
  constexpr int kSamples = 64;
  int best = 0;
  double best_d = dist(a);
  for (int k = 1; k <= kSamples; ++k) {
    const double d = dist(a + (b - a) * k / kSamples);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  double lo = a + (b - a) * std::max(0, best - 1) / kSamples, hi = a + (b - a) * std::min(kSamples, best + 1) / kSamples;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 80 && hi - lo > 1e-15 * (b - a); ++k) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    (dist(m1) < dist(m2) ? hi : lo) = dist(m1) < dist(m2) ? m2 : m1;
  }
  const double t = 0.5 * (lo + hi);
  return {t, c.evaluate(t), dist(t)};
}

}  // namespace brep
