#include "boolean/unmatched_edges.hpp"

#include <algorithm>

#include "brep/trim_projection.hpp"
#include "geom/splitting.hpp"

namespace brep::boolean {

namespace {

geom::Vec3 image(const TrimmedPatch& p, const geom::NurbsCurve2& c, double t) {
  const geom::Vec2 uv = c.evaluate(t);
  return p.surface.evaluate(uv.x(), uv.y());
}

}  // namespace

bool split_unmatched_segments(const Solid& linked, std::vector<TrimmedPatch>& patches, double reach) {
  std::vector<SegmentUse> open;
  for (const Edge& e : linked.edges()) {
    if (!e.degenerate && e.uses.size() == 1) open.push_back(e.uses.front());
  }
  if (open.size() < 2) return false;
  std::vector<geom::Vec3> ends;
  for (const SegmentUse& u : open) {
    const geom::NurbsCurve2& c = linked.segment(u).curve;
    ends.push_back(image(linked.patch(u.patch), c, c.first_param()));
    ends.push_back(image(linked.patch(u.patch), c, c.last_param()));
  }
  bool split = false;
  // Last segment first within each loop, so that the indices of the others stay valid.
  std::sort(open.begin(), open.end(), [](const SegmentUse& a, const SegmentUse& b) { return b < a; });
  for (const SegmentUse& u : open) {
    const TrimmedPatch& p = linked.patch(u.patch);
    const geom::NurbsCurve2& c = linked.segment(u).curve;
    const geom::Vec3 e0 = image(p, c, c.first_param()), e1 = image(p, c, c.last_param());
    std::vector<double> at;
    for (const geom::Vec3& x : ends) {
      if ((x - e0).norm() <= reach || (x - e1).norm() <= reach) continue;
      const TrimPoint near = nearest_on_trim(p.surface, c, x);
      if (near.distance <= reach) at.push_back(near.t);
    }
    if (at.empty()) continue;
    std::sort(at.begin(), at.end());
    std::vector<TrimSegment> pieces;
    double from = c.first_param();
    for (const double t : at) {
      if ((image(p, c, t) - image(p, c, from)).norm() <= reach) continue;  // the same vertex twice
      pieces.push_back({geom::segment(c, from, t), {}});
      from = t;
    }
    pieces.push_back({geom::segment(c, from, c.last_param()), {}});
    if (pieces.size() < 2) continue;
    auto& segments = patches[static_cast<std::size_t>(u.patch)].region.nodes()[static_cast<std::size_t>(u.loop)].loop.segments();
    const auto where = segments.begin() + u.segment;
    segments.insert(segments.erase(where), pieces.begin(), pieces.end());
    split = true;
  }
  return split;
}

}  // namespace brep::boolean
