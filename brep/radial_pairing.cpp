#include "brep/radial_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace brep {

namespace {

using geom::Vec2;
using geom::Vec3;

struct Spoke {
  double angle = 0.0;          // of the face's half-plane around the axis
  bool material_ahead = false;  // the solid lies on the side of increasing angle
  int index = 0;
};

// The face's half-plane direction off the edge (perpendicular to `axis`) and its outward
// normal there, or nullopt at a degenerate point.
std::optional<std::pair<Vec3, Vec3>> leaving_direction(const TrimmedPatch& patch, const TrimSegment& seg,
                                                       const Vec3& axis) {
  const geom::NurbsCurve2& c = seg.curve;
  const double t = 0.5 * (c.first_param() + c.last_param());
  Vec2 d[2];
  c.derivatives(t, 1, d);
  const geom::SurfaceD1 s = patch.surface.evaluate_d1(d[0].x(), d[0].y());
  // The trimmed region lies left of the segment in the domain.
  Vec3 inward = s.du * -d[1].y() + s.dv * d[1].x();
  inward -= axis * inward.dot(axis);
  const Vec3 normal = patch.outward_normal(d[0].x(), d[0].y());
  const double length = inward.norm();
  if (!(length > 0.0) || !(normal.norm() > 0.0)) return std::nullopt;
  return std::make_pair(Vec3(inward / length), normal);
}

}  // namespace

std::optional<std::vector<std::pair<int, int>>> pair_around_edge(const std::vector<TrimmedPatch>& patches,
                                                                std::span<const SegmentUse> uses,
                                                                const geom::Vec3& axis, double angle_tolerance) {
  const std::size_t n = uses.size();
  if (n < 2 || n % 2 != 0 || !(axis.norm() > 0.0)) return std::nullopt;
  const Vec3 t = axis.normalized();
  std::vector<Spoke> spokes;
  Vec3 e1 = Vec3::Zero(), e2 = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const TrimmedPatch& patch = patches[static_cast<std::size_t>(uses[k].patch)];
    const TrimSegment& seg =
        patch.region.loop(uses[k].loop).segments()[static_cast<std::size_t>(uses[k].segment)];
    const auto leaving = leaving_direction(patch, seg, t);
    if (!leaving) return std::nullopt;
    const auto& [dir, normal] = *leaving;
    if (k == 0) e1 = dir, e2 = t.cross(dir);
    const Vec3 ahead = t.cross(dir);
    spokes.push_back({std::atan2(dir.dot(e2), dir.dot(e1)), -normal.dot(ahead) > 0.0, static_cast<int>(k)});
  }
  std::sort(spokes.begin(), spokes.end(), [](const Spoke& a, const Spoke& b) { return a.angle < b.angle; });
  for (std::size_t k = 0; k < n; ++k) {
    const Spoke& a = spokes[k];
    const Spoke& b = spokes[(k + 1) % n];
    double gap = b.angle - a.angle;
    if (k + 1 == n) gap += 2.0 * std::numbers::pi;
    if (gap <= angle_tolerance || a.material_ahead == b.material_ahead) return std::nullopt;
  }
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < n; ++k) {
    if (spokes[k].material_ahead) pairs.emplace_back(spokes[k].index, spokes[(k + 1) % n].index);
  }
  return pairs;
}

}  // namespace brep
