#include "hss/continuity.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::hss {

double largest_derivative_jump(const TrimmedLevels& levels, int order, int samples) {
  if (order < 0 || order > 3 || samples < 1) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("largest_derivative_jump: order {} (0 to 3) with {} samples (at least 1)", order, samples));
  }
  const Solid& shell = levels.shell;
  double worst = 0.0;
  for (const Edge& e : shell.edges()) {
    if (e.uses.size() != 2) continue;
    const geom::NurbsSurface& a = shell.patch(e.uses[0].patch).surface;
    const geom::NurbsSurface& b = shell.patch(e.uses[1].patch).surface;
    const geom::NurbsCurve2& c = shell.segment(e.uses[0]).curve;
    for (int k = 0; k <= samples; ++k) {
      const geom::Vec2 uv = c.evaluate(c.first_param() + (c.last_param() - c.first_param()) * k / samples);
      geom::Vec3 da[4][4], db[4][4];
      a.derivatives(uv.x(), uv.y(), order, da);
      b.derivatives(uv.x(), uv.y(), order, db);
      for (int i = 0; i <= order; ++i) worst = std::max(worst, (da[i][order - i] - db[i][order - i]).norm());
    }
  }
  return worst;
}

}  // namespace brep::hss
