#include "brep/validity.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/shell_components.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/splitting.hpp"

namespace brep {

using geom::Vec2;
using geom::Vec3;

std::string_view to_string(DefectKind kind) {
  switch (kind) {
    case DefectKind::kLoopNotClosed: return "loop not closed";
    case DefectKind::kTrimOutsideDomain: return "trim outside the surface's domain";
    case DefectKind::kCrossingLoops: return "crossing loops";
    case DefectKind::kUnlinkedSegment: return "unlinked segment";
    case DefectKind::kUnmatchedEdge: return "unmatched edge";
    case DefectKind::kOvercrowdedEdge: return "edge with more than two uses";
    case DefectKind::kTwinsApart: return "twins apart";
    case DefectKind::kInconsistentOrientation: return "inconsistent orientation";
    case DefectKind::kDegenerateNotPoint: return "degenerate edge is not a point";
    case DefectKind::kMisnestedShells: return "misnested shells";
  }
  return "unknown";
}

namespace {

constexpr int kSamples = 9;  // per segment, for the distance and direction checks

Vec3 on_surface(const TrimmedPatch& p, const Vec2& uv) { return p.surface.evaluate(uv.x(), uv.y()); }

// The segment's 3D point and direction (as the outward orientation traverses it) at t.
std::pair<Vec3, Vec3> trace(const TrimmedPatch& p, const TrimSegment& s, double t) {
  Vec2 d[2];
  s.curve.derivatives(t, 1, d);
  const geom::SurfaceD1 sd = p.surface.evaluate_d1(d[0].x(), d[0].y());
  return {sd.point, p.orientation_sign() * (sd.du * d[1].x() + sd.dv * d[1].y())};
}

double param_at(const TrimSegment& s, int i) {
  const double a = s.curve.first_param(), b = s.curve.last_param();
  return a + (b - a) * (i + 0.5) / kSamples;
}

// Whether the curve itself (not just its control polygon, which bulges past arcs) leaves the
// box: pieces whose control box pokes out are halved until they are inside or a point of
// theirs is found outside.
bool leaves(const geom::NurbsCurve2& c, const geom::Box2& box, int depth) {
  const geom::Box2 hull = geom::control_box(c);
  if (box.contains(hull.min) && box.contains(hull.max)) return false;
  for (double t : {c.first_param(), 0.5 * (c.first_param() + c.last_param()), c.last_param()}) {
    if (!box.contains(c.evaluate(t))) return true;
  }
  constexpr int kMaxDepth = 20;
  if (depth >= kMaxDepth) return false;  // excursions below 2^-20 of the curve: rounding
  for (const auto& piece : geom::bezier_segments(c)) {
    if (piece.first_param() == c.first_param() && piece.last_param() == c.last_param()) {
      const auto halves = geom::split(piece, 0.5 * (piece.first_param() + piece.last_param()));
      if (leaves(halves.first, box, depth + 1) || leaves(halves.second, box, depth + 1)) return true;
    } else if (leaves(piece, box, depth + 1)) {
      return true;
    }
  }
  return false;
}

void check_loops(const Solid& solid, const Tolerance& tol, std::vector<Defect>& out) {
  for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
    const TrimmedPatch& patch = solid.patch(p);
    const geom::NurbsSurface& s = patch.surface;
    const double uv_tol = parametric_tolerance(s, tol.linear);
    const geom::Box2 domain{Vec2(s.first_u(), s.first_v()), Vec2(s.last_u(), s.last_v())};
    for (int l = 0; l < patch.region.size(); ++l) {
      const auto& segments = patch.region.loop(l).segments();
      for (int k = 0; k < static_cast<int>(segments.size()); ++k) {
        const TrimSegment& seg = segments[static_cast<std::size_t>(k)];
        const TrimSegment& next = segments[(static_cast<std::size_t>(k) + 1) % segments.size()];
        const double gap = (on_surface(patch, seg.end()) - on_surface(patch, next.start())).norm();
        if (gap > tol.linear) {
          out.push_back({DefectKind::kLoopNotClosed, p, l, k,
                         fmt::format("patch {} loop {}: segment {} ends {:.3g} away from where segment {} starts", p,
                                     l, k, gap, (k + 1) % static_cast<int>(segments.size()))});
        }
        if (leaves(seg.curve, domain.inflated(uv_tol), 0)) {
          out.push_back({DefectKind::kTrimOutsideDomain, p, l, k,
                         fmt::format("patch {} loop {} segment {}: the trim curve leaves the domain [{}, {}] x [{}, {}]",
                                     p, l, k, s.first_u(), s.last_u(), s.first_v(), s.last_v())});
        }
        if (!seg.edge.valid()) {
          out.push_back({DefectKind::kUnlinkedSegment, p, l, k,
                         fmt::format("patch {} loop {} segment {} is linked to no edge", p, l, k)});
        }
      }
    }
    // Nesting and crossing, by rebuilding the tree from the loops as stored.
    std::vector<TrimLoop> loops;
    for (const CsgNode& node : patch.region.nodes()) loops.push_back(node.loop);
    try {
      CsgTree2D::from_handedness(std::move(loops), uv_tol);
    } catch (const Error& e) {
      out.push_back({DefectKind::kCrossingLoops, p, -1, -1, fmt::format("patch {}: {}", p, e.what())});
    }
  }
}

// Largest distance from samples of one use to the edge's curve, and whether the use runs
// with (+1) or against (-1) the curve.
std::pair<double, int> against_curve(const Solid& solid, const SegmentUse& use, const geom::NurbsCurve3& curve) {
  const TrimmedPatch& patch = solid.patch(use.patch);
  const TrimSegment& seg = solid.segment(use);
  double worst = 0.0;
  double agreement = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const auto [point, direction] = trace(patch, seg, param_at(seg, i));
    const auto nearest = geom::closest_point(curve, point);
    worst = std::max(worst, nearest.distance);
    agreement += direction.dot(curve.derivative(nearest.u, 1));
  }
  return {worst, agreement >= 0.0 ? 1 : -1};
}

void check_edges(const Solid& solid, const Tolerance& tol, std::vector<Defect>& out) {
  for (int e = 0; e < static_cast<int>(solid.edges().size()); ++e) {
    const Edge& edge = solid.edges()[static_cast<std::size_t>(e)];
    if (edge.uses.empty()) continue;
    const SegmentUse& first = edge.uses.front();
    if (edge.degenerate) {
      for (const SegmentUse& u : edge.uses) {
        const TrimmedPatch& patch = solid.patch(u.patch);
        const TrimSegment& seg = solid.segment(u);
        const Vec3 a = on_surface(patch, seg.start());
        for (int i = 0; i < kSamples; ++i) {
          const double d = (trace(patch, seg, param_at(seg, i)).first - a).norm();
          if (d > tol.linear) {
            out.push_back({DefectKind::kDegenerateNotPoint, u.patch, u.loop, u.segment,
                           fmt::format("edge {} is marked degenerate but patch {} loop {} segment {} moves {:.3g} "
                                       "in 3D",
                                       e, u.patch, u.loop, u.segment, d)});
            break;
          }
        }
      }
      continue;
    }
    if (edge.uses.size() == 1) {
      out.push_back({DefectKind::kUnmatchedEdge, first.patch, first.loop, first.segment,
                     fmt::format("edge {} (patch {} loop {} segment {}) has no twin: the shell is open there", e,
                                 first.patch, first.loop, first.segment)});
      continue;
    }
    if (edge.uses.size() > 2) {
      out.push_back({DefectKind::kOvercrowdedEdge, first.patch, first.loop, first.segment,
                     fmt::format("edge {} is used by {} segments", e, edge.uses.size())});
      continue;
    }
    if (!edge.curve) continue;  // nothing to measure the twins against (imported edges carry one)
    const auto [d0, s0] = against_curve(solid, edge.uses[0], *edge.curve);
    const auto [d1, s1] = against_curve(solid, edge.uses[1], *edge.curve);
    for (const auto& [d, u] : {std::pair{d0, edge.uses[0]}, std::pair{d1, edge.uses[1]}}) {
      if (d > tol.linear) {
        out.push_back({DefectKind::kTwinsApart, u.patch, u.loop, u.segment,
                       fmt::format("patch {} loop {} segment {} strays {:.3g} from edge {} (tolerance {})", u.patch,
                                   u.loop, u.segment, d, e, tol.linear)});
      }
    }
    if (s0 == s1) {
      const SegmentUse& u = edge.uses[1];
      out.push_back({DefectKind::kInconsistentOrientation, u.patch, u.loop, u.segment,
                     fmt::format("edge {}: patch {} and patch {} traverse it in the same direction (one face is "
                                 "flipped)",
                                 e, edge.uses[0].patch, u.patch)});
    }
  }
}

// A solid of several closed shells is one outer shell (enclosing positive volume) with voids
// (negative) inside it: two outer shells are two solids. A piece 2e-4 across that a Boolean left
// touching the rest at points only was once taken for a void, its volume's sign lost to
// rounding, and OCCT's check called the solid an EnclosedRegion.
void check_shells(const Solid& solid, std::vector<Defect>& out) {
  const std::vector<std::vector<int>> shells = shell_components(solid);
  if (shells.size() < 2) return;
  std::vector<int> outer;
  for (std::size_t k = 0; k < shells.size(); ++k) {
    std::vector<TrimmedPatch> patches;
    for (const int p : shells[k]) patches.push_back(solid.patch(p));
    if (mass_properties(patches).volume > 0.0) outer.push_back(static_cast<int>(k));
  }
  if (outer.size() == 1) return;
  if (outer.empty()) {
    out.push_back({DefectKind::kMisnestedShells, shells.front().front(), -1, -1,
                   fmt::format("none of its {} shells encloses a positive volume: all are voids", shells.size())});
    return;
  }
  std::string which;
  for (const int k : outer) {
    which += fmt::format("{}the shell of patch {}", which.empty() ? "" : ", ", shells[static_cast<std::size_t>(k)].front());
  }
  out.push_back({DefectKind::kMisnestedShells, shells[static_cast<std::size_t>(outer[1])].front(), -1, -1,
                 fmt::format("{} of its {} shells enclose positive volumes ({}): a solid has one outer shell, the rest "
                             "are voids",
                             outer.size(), shells.size(), which)});
}

}  // namespace

std::vector<Defect> check(const Solid& solid, const Tolerance& tol) {
  std::vector<Defect> out;
  check_loops(solid, tol, out);
  check_edges(solid, tol, out);
  // Volumes mean something for closed, consistently oriented shells only.
  if (out.empty()) check_shells(solid, out);
  return out;
}

}  // namespace brep
