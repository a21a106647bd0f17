#include "brep/trimmed_patch.hpp"

#include <algorithm>

namespace brep {

namespace {

// Bound of the derivative along direction d from the differences of the net (rational
// entities: weights bounded away from zero make this a good estimate, not a strict bound).
double speed_bound(const geom::NurbsSurface& s, geom::Direction d) {
  const bool along_u = d == geom::Direction::kU;
  const auto& knots = s.knots(d);
  const int p = s.degree(d);
  double worst = 0.0;
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) {
      const int a = along_u ? i : j;
      if (a + 1 >= s.count(d)) continue;
      const geom::Vec3 q0 = s.control_point(i, j);
      const geom::Vec3 q1 = along_u ? s.control_point(i + 1, j) : s.control_point(i, j + 1);
      const double span = knots[static_cast<std::size_t>(a + p + 1)] - knots[static_cast<std::size_t>(a + 1)];
      if (span > 0.0) worst = std::max(worst, p * (q1 - q0).norm() / span);
    }
  }
  return worst;
}

}  // namespace

double parametric_tolerance(const geom::NurbsSurface& s, double linear) {
  const double speed = std::max(speed_bound(s, geom::Direction::kU), speed_bound(s, geom::Direction::kV));
  return speed > 0.0 ? linear / speed : linear;
}

}  // namespace brep
