#include "ssi/offset_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geom/closest_point.hpp"
#include "geom/knot_vector.hpp"

namespace brep::ssi {

namespace {

// Samples per knot span and direction.
constexpr int kGrid = 5;
// Samples farther than this fraction of the model size are not near: not an offset pair.
constexpr double kNearFraction = 1e-3;
// The distance may vary by this fraction of its largest value over an offset pair: more, and a
// dip between samples could reach the other surface.
constexpr double kDistanceSpread = 0.1;
// A foot whose chord to the sample leaves the normal by more than this sine is on the other
// surface's boundary: the sample lies beyond it.
constexpr double kFootSine = 0.1;

enum class OneWay {
  kGeneral,
  kWithin,    // every sample within the coincidence distance
  kPartly,    // the samples facing the other surface within it, the others beyond its edge
  kStraddle,  // facing samples at a nearly constant distance on both sides of the coincidence distance
  kOffset,    // facing samples at a nearly constant distance beyond it
};

struct Samples {
  OneWay kind = OneWay::kGeneral;
  double nearest = 0.0;  // the smallest distance of a facing sample
  double farthest = 0.0;
  geom::Box2 feet;
  // A sample within the coincidence distance whose foot is inside the other's domain, not on
  // its boundary: the surfaces overlap there, not only touch along an edge.
  bool inside_foot = false;
};

// A foot this far (x the domain's extent) inside the domain's boundary is off it.
constexpr double kInsideMargin = 1e-6;

bool inside_domain(const geom::NurbsSurface& s, double u, double v) {
  const double mu = kInsideMargin * (s.last_u() - s.first_u()), mv = kInsideMargin * (s.last_v() - s.first_v());
  return u > s.first_u() + mu && u < s.last_u() - mu && v > s.first_v() + mv && v < s.last_v() - mv;
}

std::vector<double> span_breaks(const std::vector<double>& knots, int degree, double first, double last) {
  std::vector<double> b{first};
  for (double k : geom::interior_breaks(knots, degree)) b.push_back(k);
  b.push_back(last);
  return b;
}

// Every sample of `from` against `to`. Most pairs are decided by their first two or three
// samples (far, or at distances that differ), so the scan stops as soon as that is clear.
Samples sample(const geom::NurbsSurface& from, const geom::NurbsSurface& to, double coincidence, double near) {
  const std::vector<double> bu = span_breaks(from.knots_u(), from.degree_u(), from.first_u(), from.last_u());
  const std::vector<double> bv = span_breaks(from.knots_v(), from.degree_v(), from.first_v(), from.last_v());
  double facing_min = std::numeric_limits<double>::infinity(), facing_max = 0.0;
  double beyond_min = std::numeric_limits<double>::infinity(), farthest = 0.0;
  bool inside_foot = false;
  int side = 0;
  geom::Box2 feet;
  for (std::size_t i = 0; i + 1 < bu.size(); ++i) {
    for (std::size_t j = 0; j + 1 < bv.size(); ++j) {
      for (int si = 0; si < kGrid; ++si) {
        for (int sj = 0; sj < kGrid; ++sj) {
          const double u = bu[i] + (bu[i + 1] - bu[i]) * si / (kGrid - 1);
          const double v = bv[j] + (bv[j + 1] - bv[j]) * sj / (kGrid - 1);
          const geom::Vec3 p = from.evaluate(u, v);
          const geom::SurfaceProjection foot = geom::closest_point(to, p);
          const double d = foot.distance;
          const geom::Vec3 chord = p - foot.point;
          const geom::Vec3 n = to.normal(foot.u, foot.v);
          const bool facing = d <= coincidence || n.cross(chord).norm() <= kFootSine * d;
          // Far where it faces the other: no offset pair. Far beyond the other's edge: the
          // surfaces may still coincide where they do face (coaxial cylinders overlapping by
          // a hundredth of their height).
          if (d > near && facing) return {};
          farthest = std::max(farthest, d);
          if (!facing) {
            beyond_min = std::min(beyond_min, d);
            continue;
          }
          // Offset and coincident surfaces have parallel normals where they face; a facing
          // sample across the other's tangent plane is where they cross or will (a box's face
          // that crosses a plane near its edge, facing it at one sample only, is not apart).
          if (n.cross(from.normal(u, v)).norm() > kFootSine) return {};
          feet.extend(geom::Vec2(foot.u, foot.v));
          if (d <= coincidence && inside_domain(to, foot.u, foot.v)) inside_foot = true;
          if (d > coincidence) {
            const int s = chord.dot(n) > 0.0 ? 1 : -1;
            if (side != 0 && s != side) return {};  // the surfaces cross
            side = s;
          }
          facing_min = std::min(facing_min, d);
          facing_max = std::max(facing_max, d);
          if (facing_max > coincidence && facing_max - facing_min > kDistanceSpread * facing_max) return {};
        }
      }
    }
  }
  if (!std::isfinite(facing_min)) return {};
  if (farthest <= coincidence) return {OneWay::kWithin, facing_min, farthest, feet, inside_foot};
  // Beyond the other's edge the surface must stay at least as far as it faces it.
  if (beyond_min < (1.0 - kDistanceSpread) * facing_min) return {};
  const OneWay kind = facing_max <= coincidence ? OneWay::kPartly
                      : facing_min <= coincidence ? OneWay::kStraddle
                                                  : OneWay::kOffset;
  return {kind, facing_min, facing_max, feet, inside_foot};
}

}  // namespace

OffsetPair classify_offset(const geom::NurbsSurface& a, const geom::NurbsSurface& b, double coincidence,
                           double apart, double model_size) {
  if (!(coincidence > 0.0)) return {};
  const double near = std::max(kNearFraction * model_size, 2.0 * apart);
  const Samples ab = sample(a, b, coincidence, near);
  const Samples ba = sample(b, a, coincidence, near);
  OffsetPair out;
  if (ab.kind == OneWay::kWithin || ba.kind == OneWay::kWithin) {
    out.kind = OffsetKind::kCoincident;
    out.distance = std::max(ab.kind == OneWay::kWithin ? ab.farthest : 0.0, ba.kind == OneWay::kWithin ? ba.farthest : 0.0);
    out.a_on_b = ab.kind == OneWay::kWithin;
    out.b_on_a = ba.kind == OneWay::kWithin;
    out.feet_on_b = ab.feet;
    out.feet_on_a = ba.feet;
    return out;
  }
  // Each lies on the other where they face, and beyond its edges elsewhere, and somewhere
  // one's point has its foot inside the other's domain: one surface in part of both domains
  // (coaxial cylinders of one radius overlapping in height). Feet only on edges: they touch.
  if (ab.kind == OneWay::kPartly && ba.kind == OneWay::kPartly && (ab.inside_foot || ba.inside_foot)) {
    out.kind = OffsetKind::kCoincident;
    out.distance = std::max(ab.farthest, ba.farthest);  // where they face
    out.feet_on_b = ab.feet;
    out.feet_on_a = ba.feet;
    return out;
  }
  // One surface wholly beyond the other's reach misses it, whatever the other does past it.
  for (const Samples& s : {ab, ba}) {
    if (s.kind == OneWay::kOffset && s.nearest > apart) {
      out.kind = OffsetKind::kApart;
      out.distance = s.nearest;
      return out;
    }
  }
  for (const Samples& s : {ab, ba}) {
    if (s.kind == OneWay::kOffset || s.kind == OneWay::kStraddle) {
      out.kind = OffsetKind::kAmbiguous;
      out.distance = s.farthest;
      return out;
    }
  }
  return out;
}

}  // namespace brep::ssi
