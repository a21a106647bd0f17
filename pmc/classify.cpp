#include "pmc/classify.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/splitting.hpp"

namespace brep::pmc {

namespace {

using geom::Vec2;
using geom::Vec3;

// Ray directions: a fixed sequence spread over the sphere (a golden-angle spiral), none along
// the axes or the diagonals where primitives' seams, edges and vertices line up.
Vec3 direction(int k) {
  constexpr double kGoldenAngle = 2.399963229728653;  // pi (3 - sqrt 5)
  constexpr double kGoldenFraction = 0.6180339887498949;
  const double z = std::clamp(1.0 - 2.0 * std::fmod(k * kGoldenFraction + 0.1234567, 1.0), -0.999, 0.999);
  const double r = std::sqrt(1.0 - z * z);
  const double a = kGoldenAngle * (k + 0.3711);
  return Vec3(r * std::cos(a), r * std::sin(a), z).normalized();
}

}  // namespace

SolidClassifier::SolidClassifier(const Solid& solid, const ClassifyOptions& options)
    : solid_(solid), options_(options) {
  std::vector<geom::Box3> boxes;
  for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
    const TrimmedPatch& patch = solid.patch(p);
    uv_tolerance_.push_back(parametric_tolerance(patch.surface, options.tolerance));
    regions_.emplace_back(patch.region);
    for (geom::BezierPatch& b : geom::bezier_patches(patch.surface)) {
      boxes.push_back(b.control_box().inflated(options.tolerance));
      bounds_.extend(boxes.back());
      pieces_.push_back({std::move(b), p});
    }
  }
  tree_ = BoxTree(std::move(boxes));
  // The near-boundary test needs boxes that hug the surfaces: pieces subdivided until flat
  // relative to the solid (a point inside a whole piece's box is usually far from it).
  const double flat = kShellFlatness * bounds_.diagonal();
  std::vector<geom::Box3> shell;
  for (const Piece& piece : pieces_) {
    std::vector<std::pair<geom::BezierPatch, int>> stack{{piece.bezier, 0}};
    while (!stack.empty()) {
      auto [b, depth] = std::move(stack.back());
      stack.pop_back();
      if (depth >= kShellDepth || b.flatness() <= flat) {
        shell.push_back(b.control_box().inflated(options.tolerance));
        shell_pieces_.push_back({piece.patch, b.u0(), b.u1(), b.v0(), b.v1()});
        continue;
      }
      const bool along_u = (b.evaluate(b.u1(), 0.5 * (b.v0() + b.v1())) - b.evaluate(b.u0(), 0.5 * (b.v0() + b.v1()))).norm() >=
                           (b.evaluate(0.5 * (b.u0() + b.u1()), b.v1()) - b.evaluate(0.5 * (b.u0() + b.u1()), b.v0())).norm();
      auto halves = along_u ? b.split(geom::Direction::kU, 0.5 * (b.u0() + b.u1()))
                            : b.split(geom::Direction::kV, 0.5 * (b.v0() + b.v1()));
      stack.emplace_back(std::move(halves.first), depth + 1);
      stack.emplace_back(std::move(halves.second), depth + 1);
    }
  }
  shell_ = BoxTree(std::move(shell));
}

std::vector<SolidClassifier::TrimmedHit> SolidClassifier::trimmed_hits(const Ray& ray, double t_min) const {
  const RayPatchOptions ro{0.1 * options_.tolerance, options_.grazing, 80, 4096};
  std::vector<std::vector<RayHit>> per_patch(solid_.patches().size());
  const double far = (bounds_.center() - ray.origin).norm() + bounds_.diagonal();
  tree_.along(ray, t_min, far, [&](int i) {
    const Piece& piece = pieces_[static_cast<std::size_t>(i)];
    const std::vector<RayHit> h = intersect(ray, piece.bezier, solid_.patch(piece.patch).surface, ro);
    auto& list = per_patch[static_cast<std::size_t>(piece.patch)];
    list.insert(list.end(), h.begin(), h.end());
  });
  std::vector<TrimmedHit> out;
  for (int p = 0; p < static_cast<int>(per_patch.size()); ++p) {
    auto& list = per_patch[static_cast<std::size_t>(p)];
    merge_duplicates(list, options_.tolerance);
    for (const RayHit& h : list) {
      if (h.t < t_min) continue;
      const Containment c = regions_[static_cast<std::size_t>(p)].classify(Vec2(h.u, h.v), uv_tolerance_[static_cast<std::size_t>(p)]);
      if (c != Containment::kOut) out.push_back({h, p, c});
    }
  }
  std::sort(out.begin(), out.end(), [](const TrimmedHit& a, const TrimmedHit& b) { return a.hit.t < b.hit.t; });
  return out;
}

namespace {

// The foot of p on the surface within the rectangle: Newton on the squared distance from the
// rectangle's centre, kept in the rectangle (flat sub-pieces: it converges at once).
geom::Vec2 foot_in(const geom::NurbsSurface& s, const Vec3& p, double u0, double u1, double v0, double v1) {
  constexpr int kSteps = 12;
  Vec2 uv(0.5 * (u0 + u1), 0.5 * (v0 + v1));
  for (int it = 0; it < kSteps; ++it) {
    const geom::SurfaceD1 d = s.evaluate_d1(uv.x(), uv.y());
    const Vec3 r = d.point - p;
    Eigen::Matrix2d j;
    j << d.du.dot(d.du), d.du.dot(d.dv), d.du.dot(d.dv), d.dv.dot(d.dv);
    const Vec2 g(d.du.dot(r), d.dv.dot(r));
    const Vec2 step = j.ldlt().solve(-g);
    if (!step.allFinite()) break;
    const Vec2 next(std::clamp(uv.x() + step.x(), u0, u1), std::clamp(uv.y() + step.y(), v0, v1));
    const bool done = (next - uv).norm() <= 1e-14 * ((u1 - u0) + (v1 - v0));
    uv = next;
    if (done) break;
  }
  return uv;
}

}  // namespace

bool SolidClassifier::near_boundary(const Vec3& p) const {
  std::vector<int> outside;  // patches whose surface is near but whose trimmed region may not be
  bool on = false;
  shell_.near(p, options_.tolerance, [&](int i) {
    if (on) return;
    const ShellPiece& piece = shell_pieces_[static_cast<std::size_t>(i)];
    const TrimmedPatch& patch = solid_.patch(piece.patch);
    const Vec2 uv = foot_in(patch.surface, p, piece.u0, piece.u1, piece.v0, piece.v1);
    if ((patch.surface.evaluate(uv.x(), uv.y()) - p).norm() > options_.tolerance) return;
    if (regions_[static_cast<std::size_t>(piece.patch)].classify(uv, uv_tolerance_[static_cast<std::size_t>(piece.patch)]) != Containment::kOut) {
      on = true;
    } else {
      outside.push_back(piece.patch);
    }
  });
  if (on) return true;
  std::sort(outside.begin(), outside.end());
  outside.erase(std::unique(outside.begin(), outside.end()), outside.end());
  // The nearest point of such a trimmed patch lies on its boundary: its edges.
  for (int i : outside) {
    const TrimmedPatch& patch = solid_.patch(i);
    for (const CsgNode& node : patch.region.nodes()) {
      for (const TrimSegment& seg : node.loop.segments()) {
        if (seg.edge.valid() && solid_.edge(seg.edge).curve) {
          const geom::NurbsCurve3& curve = *solid_.edge(seg.edge).curve;
          if (geom::control_box(curve).squared_distance(p) > options_.tolerance * options_.tolerance) continue;
          if (geom::closest_point(curve, p).distance <= options_.tolerance) return true;
          continue;
        }
        constexpr int kSamples = 256;  // edges without a 3D curve (degenerate ones are points)
        for (int k = 0; k <= kSamples; ++k) {
          const double t = seg.curve.first_param() + (seg.curve.last_param() - seg.curve.first_param()) * k / kSamples;
          const Vec2 uv = seg.curve.evaluate(t);
          if ((patch.surface.evaluate(uv.x(), uv.y()) - p).norm() <= options_.tolerance) return true;
        }
      }
    }
  }
  return false;
}

Containment SolidClassifier::classify(const Vec3& p) const {
  if (!bounds_.contains(p)) return Containment::kOut;
  if (near_boundary(p)) return Containment::kOn;
  int best_doubt = std::numeric_limits<int>::max();
  Containment best = Containment::kOut;
  for (int k = 0; k < options_.max_rays; ++k) {
    const Ray ray{p, direction(k)};
    int crossings = 0, doubtful = 0;
    for (const TrimmedHit& h : trimmed_hits(ray, 0.0)) {
      if (h.region == Containment::kOn || h.hit.grazing || h.hit.t <= options_.tolerance) ++doubtful;
      ++crossings;
    }
    const Containment c = crossings % 2 == 1 ? Containment::kIn : Containment::kOut;
    if (doubtful == 0) return c;
    if (doubtful < best_doubt) best_doubt = doubtful, best = c;
  }
  return best;
}

std::vector<Containment> SolidClassifier::classify(std::span<const Vec3> points, int threads) const {
  std::vector<Containment> out(points.size(), Containment::kOut);
  const auto run = [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) out[i] = classify(points[i]);
  };
  if (threads == 1) {
    run(tbb::blocked_range<std::size_t>(0, points.size()));
    return out;
  }
  std::optional<tbb::global_control> limit;
  if (threads > 1) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16), run);
  return out;
}

Containment classify(const Solid& solid, const Vec3& p, const ClassifyOptions& options) {
  return SolidClassifier(solid, options).classify(p);
}

}  // namespace brep::pmc
