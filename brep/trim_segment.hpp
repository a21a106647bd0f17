#pragma once
// One piece of a trim loop: a 2D NURBS curve in the patch's parameter domain, tied to the
// solid's edge table where it bounds an edge.

#include <compare>

#include "geom/nurbs_curve.hpp"

namespace brep {

// Index into Solid::edges(); invalid (-1) for a segment not (yet) linked to an edge.
struct EdgeId {
  int index = -1;
  bool valid() const { return index >= 0; }
  auto operator<=>(const EdgeId&) const = default;
};

struct TrimSegment {
  geom::NurbsCurve2 curve;
  EdgeId edge;

  geom::Vec2 start() const { return curve.evaluate(curve.first_param()); }
  geom::Vec2 end() const { return curve.evaluate(curve.last_param()); }
};

}  // namespace brep
