#include "boolean/boolean.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"
#include "boolean/arrangement.hpp"
#include "boolean/cut_curves.hpp"
#include "boolean/collinear_edges.hpp"
#include "boolean/face_merging.hpp"
#include "boolean/repeated_curves.hpp"
#include "boolean/result_solids.hpp"
#include "brep/region_faces.hpp"
#include "brep/trim_projection.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/curve_intersection.hpp"
#include "geom/line_segment.hpp"
#include "pmc/classify.hpp"

namespace brep::boolean {

namespace {

// Open edges named in the error about a solid that is not closed.
constexpr int kNamedOpenEdges = 5;

struct Side {
  const Solid& solid;
  std::vector<std::vector<geom::NurbsCurve2>> cuts;    // per patch, the cut curves across it
  std::vector<std::vector<geom::NurbsCurve2>> along;   // per patch, cut curves along its trims
  std::vector<std::vector<geom::Vec2>> splits;         // per patch, more points that split its trims
};


// A patch is cut twice along one curve by two patches of the other solid that meet along it
// (a cone's base circle on a cylinder's wall, from the cone's cap and from its side): once.
void drop_repeated(const Solid& solid, Side& side, double tol) {
  for (std::size_t p = 0; p < solid.patches().size(); ++p) {
    std::vector<geom::NurbsCurve2>& cuts = side.cuts[p];
    if (cuts.size() < 2) continue;
    std::vector<const geom::NurbsCurve2*> curves;
    for (const geom::NurbsCurve2& c : cuts) curves.push_back(&c);
    const std::vector<std::size_t> keep = distinct_curves(curves, parametric_tolerance(solid.patch(static_cast<int>(p)).surface, tol));
    if (keep.size() == cuts.size()) continue;
    std::vector<geom::NurbsCurve2> kept;
    for (const std::size_t i : keep) kept.push_back(std::move(cuts[i]));
    cuts = std::move(kept);
  }
}

// Where a cut ends on a trim it splits the edge there, on every patch that uses the edge (the
// twin segment of a neighbouring patch, or the seam's other side), not only on the patch it cuts.
void propagate_splits(const Solid& solid, Side& side, double tol) {
  for (std::size_t p = 0; p < solid.patches().size(); ++p) {
    const TrimmedPatch& patch = solid.patches()[p];
    const double ptol = parametric_tolerance(patch.surface, kVertexReach * tol);
    std::vector<geom::Vec2> ends;
    for (const auto* list : {&side.cuts[p], &side.along[p]}) {
      for (const geom::NurbsCurve2& c : *list) {
        ends.push_back(c.evaluate(c.first_param()));
        ends.push_back(c.evaluate(c.last_param()));
      }
    }
    for (const geom::Vec2& q : ends) {
      for (int l = 0; l < patch.region.size(); ++l) {
        const auto& segments = patch.region.loop(l).segments();
        for (int k = 0; k < static_cast<int>(segments.size()); ++k) {
          const TrimSegment& seg = segments[static_cast<std::size_t>(k)];
          if (!seg.edge.valid() || geom::closest_point(seg.curve, q).distance > ptol) continue;
          const geom::Vec3 x = patch.surface.evaluate(q[0], q[1]);
          for (const SegmentUse& use : solid.edge(seg.edge).uses) {
            if (use.patch == static_cast<int>(p) && use.loop == l && use.segment == k) continue;
            const TrimmedPatch& other = solid.patch(use.patch);
            const TrimPoint near = nearest_on_trim(other.surface, solid.segment(use).curve, x);
            if (near.distance <= kVertexReach * tol) side.splits[static_cast<std::size_t>(use.patch)].push_back(near.uv);
          }
        }
      }
    }
  }
}

// The surface across each trim of each patch: the other patch that uses the trim's edge.
std::vector<TrimNeighbours> trim_neighbours(const Solid& solid) {
  std::vector<TrimNeighbours> out(solid.patches().size());
  for (std::size_t p = 0; p < solid.patches().size(); ++p) {
    const TrimmedPatch& patch = solid.patches()[p];
    for (int l = 0; l < patch.region.size(); ++l) {
      std::vector<const geom::NurbsSurface*>& across = out[p].emplace_back();
      for (const TrimSegment& seg : patch.region.loop(l).segments()) {
        const geom::NurbsSurface* other = nullptr;
        if (seg.edge.valid()) {
          for (const SegmentUse& use : solid.edge(seg.edge).uses) {
            if (use.patch != static_cast<int>(p)) other = &solid.patch(use.patch).surface;
          }
        }
        across.push_back(other);
      }
    }
  }
  return out;
}

// A result whose pieces did not meet within the tolerance: the operation at a larger one may
// still make a valid solid (see BooleanOptions::max_tolerance_growth).
struct InvalidResult : Error {
  explicit InvalidResult(const std::string& why) : Error(ErrorCode::kNotConverged, why) {}
};

enum class Fate { kDrop, kKeep, kFlip };

// Where a piece of one operand's boundary lies against the other solid; on its boundary, with
// the outward normals agreeing or opposed.
enum class Where { kIn, kOut, kOnSame, kOnOpposite };

// What the boundary formula does with a piece of one operand's boundary (`first`: of A). Pieces
// on the other's boundary: with agreeing normals the two solids share that face, kept once (A's)
// by union and intersection and by neither in A - B; with opposed normals the solids touch
// there, and only A - B keeps A's piece (B's material ends where A's goes on).
Fate fate(Operation op, bool first, Where where) {
  switch (op) {
    case Operation::kUnion:
      if (where == Where::kOut) return Fate::kKeep;
      return where == Where::kOnSame && first ? Fate::kKeep : Fate::kDrop;
    case Operation::kIntersection:
      if (where == Where::kIn) return Fate::kKeep;
      return where == Where::kOnSame && first ? Fate::kKeep : Fate::kDrop;
    case Operation::kDifference:
      if (first) return where == Where::kOut || where == Where::kOnOpposite ? Fate::kKeep : Fate::kDrop;
      return where == Where::kIn ? Fate::kFlip : Fate::kDrop;
  }
  return Fate::kDrop;
}

// A point of the other solid's boundary near p: the patch, the distance, the outward normal.
struct FaceFoot {
  std::size_t patch = 0;
  double distance = 0.0;
  geom::Vec3 normal;
};

// The first patch of `other` (`boxes`: its patches' tight boxes) with a point of its trimmed
// region within `reach` of p where `accept` takes its outward normal.
std::optional<FaceFoot> foot_on_boundary(const geom::Vec3& p, const Solid& other, const std::vector<geom::Box3>& boxes,
                                         double reach, double tol,
                                         const std::function<bool(const geom::Vec3&)>& accept) {
  for (std::size_t k = 0; k < other.patches().size(); ++k) {
    const TrimmedPatch& q = other.patches()[k];
    if (!boxes[k].contains(p, reach)) continue;
    const geom::SurfaceProjection foot = geom::closest_point(q.surface, p);
    if (foot.distance > reach) continue;
    if (q.region.classify(geom::Vec2(foot.u, foot.v), parametric_tolerance(q.surface, tol)) != Containment::kIn) continue;
    const geom::Vec3 m = q.outward_normal(foot.u, foot.v);
    if (accept(m)) return FaceFoot{k, foot.distance, m};
  }
  return std::nullopt;
}

// Normals closer to parallel than this sine are those of one face or of offset faces.
constexpr double kFenceSine = 1e-6;

// A point the classifier puts inside or outside that lies within kOffsetReach tolerances of a
// face of the other solid parallel to its own is on the fence between one face and two: the
// distance is about the tolerance, and rounding decides each point's side (concentric spheres a
// tolerance apart: one sphere's point came out on the other, the other's point outside the
// first, and the union kept both spheres). The operation runs again at a larger tolerance.
void require_off_the_fence(const geom::Vec3& p, const geom::Vec3& n, const Solid& other,
                           const std::vector<geom::Box3>& boxes, double tol) {
  const auto parallel = [&](const geom::Vec3& m) { return n.cross(m).norm() <= kFenceSine * n.norm() * m.norm(); };
  if (const auto f = foot_on_boundary(p, other, boxes, kOffsetReach * tol, tol, parallel)) {
    throw InvalidResult(fmt::format("boolean: a face lies {:.3g} from a parallel face of the other solid (patch {}), "
                                    "about the tolerance ({:.3g}): neither one face nor two",
                                    f->distance, f->patch, tol));
  }
}

// Where the point p of a face with outward normal n lies against the other solid: inside,
// outside, or on a patch of its boundary, comparing the normals there. Nothing when p is on the
// other's boundary but on no patch's interior (an edge): a face cannot be decided from there.
// (`boxes`: the other's patches' tight boxes.)
std::optional<Where> locate(const geom::Vec3& p, const geom::Vec3& n, const Solid& other,
                            const pmc::SolidClassifier& classifier, const std::vector<geom::Box3>& boxes, double tol) {
  const Containment c = classifier.classify(p);
  if (c != Containment::kOn) {
    require_off_the_fence(p, n, other, boxes, tol);
    return c == Containment::kIn ? Where::kIn : Where::kOut;
  }
  const auto any = [](const geom::Vec3&) { return true; };
  const auto f = foot_on_boundary(p, other, boxes, kVertexReach * tol, tol, any);
  if (!f) return std::nullopt;
  return n.dot(f->normal) > 0.0 ? Where::kOnSame : Where::kOnOpposite;
}

// Face points this far from every curve (x the domain's diagonal) are taken at once.
constexpr double kClearFacePoint = 1e-3;
// Where no face point is found, offsets from this many parametric tolerances down by this
// ratio are tried.
constexpr double kSliverOffsets = 4.0;
constexpr double kSliverRatio = 0.95;
// The first crossing of a segment's normal with another curve is found to this fraction of the
// parametric tolerance.
constexpr double kMidwayPrecision = 1e-3;
// The winding number's tolerance at that midway point, as a fraction of the parametric one.
constexpr double kMidwayWinding = 0.25;

// A point of the face to the left of the cycle, well inside it: next to the middle of one of its
// segments (a cut one where there is one), as far to the left as stays clear of every curve.
std::optional<geom::Vec2> face_point(const TrimmedPatch& patch, const Cycle& cycle,
                                     const std::vector<geom::NurbsCurve2>& curves, double ptol) {
  const geom::Box2 domain = [&] {
    geom::Box2 b;
    b.extend(geom::Vec2(patch.surface.first_u(), patch.surface.first_v()));
    b.extend(geom::Vec2(patch.surface.last_u(), patch.surface.last_v()));
    return b;
  }();
  std::vector<int> order;
  for (int k = 0; k < cycle.loop.size(); ++k) {
    if (cycle.is_cut[static_cast<std::size_t>(k)]) order.push_back(k);
  }
  for (int k = 0; k < cycle.loop.size(); ++k) {
    if (!cycle.is_cut[static_cast<std::size_t>(k)]) order.push_back(k);
  }
  const bool ccw = cycle.loop.counter_clockwise();
  const RegionClassifier region(patch.region);
  const std::vector<geom::BezierPolygon2> cycle_pieces = cycle.loop.bezier_pieces();
  const geom::Box2 cycle_box = cycle.loop.bounds();
  // A curve's control box holds it: a point that far from the box is that far from the curve.
  std::vector<geom::Box2> boxes;
  for (const geom::NurbsCurve2& c : curves) boxes.push_back(geom::control_box(c));
  std::vector<std::optional<geom::CurveProjector<2>>> projectors(curves.size());
  const auto near = [&](std::size_t at, const geom::Vec2& q, double radius) {
    if (!projectors[at]) projectors[at].emplace(curves[at]);
    return projectors[at]->within(q, radius);
  };
  // A point a hair from a curve may be classified from the wrong side where the solids touch
  // (next to a tangent line the other surface is within the tolerance): the first point clear
  // by a good margin is taken, else the clearest one found.
  const auto clear_of = [&](const geom::Vec2& q, double radius) {
    for (std::size_t at = 0; at < curves.size(); ++at) {
      if (boxes[at].squared_distance(q) < radius * radius && near(at, q, radius)) {
        return false;
      }
    }
    return true;
  };
  // No curve crosses the way from the segment to p + delta * left (the face there is this
  // cycle's, not one nested in it a hair inside: a hole 10 tolerances in from a trim): the discs
  // of radius t / 2 around the points t = delta / 2, delta / 4, ... from the segment cover it.
  const auto reached = [&](const geom::Vec2& p, const geom::Vec2& left, double delta) {
    for (double t = 0.5 * delta; t > ptol; t *= 0.5) {
      if (!clear_of(p + t * left, 0.5 * t)) return false;
    }
    return true;
  };
  // On the cycle's left, not across a thin part of its face (a lens near a pole is far
  // thinner in one parameter than the other): inside a counter-clockwise cycle, outside a
  // clockwise one.
  const auto on_left = [&](const geom::Vec2& q, double within) {
    const std::optional<int> winding =
        cycle_box.contains(q, within) ? TrimLoop::winding_number(cycle_pieces, q, within) : std::optional<int>(0);
    return winding && (*winding != 0) == ccw;
  };
  const double good = kClearFacePoint * domain.diagonal();
  std::optional<geom::Vec2> best;
  double best_delta = 0.0;
  // Offsets from 1e-2 of the domain's diagonal down by halves; a sliver a few tolerances wide
  // (boxes overlapping by ten tolerances) has room only between 2 and 4 ptol, which halving
  // can step over: those are tried more finely when nothing else is found.
  // The middle of segment k and the unit normal to its left there; nothing where it has no
  // direction.
  const auto middle_and_left = [&](int k) -> std::optional<std::pair<geom::Vec2, geom::Vec2>> {
    const geom::NurbsCurve2& c = cycle.loop.segments()[static_cast<std::size_t>(k)].curve;
    const double tm = 0.5 * (c.first_param() + c.last_param());
    const geom::Vec2 p = c.evaluate(tm), d = c.derivative(tm, 1);
    if (!(d.norm() > 0.0)) return std::nullopt;
    return std::pair{p, geom::Vec2(-d.y() / d.norm(), d.x() / d.norm())};
  };
  const auto search = [&](double from, double ratio) -> std::optional<geom::Vec2> {
    for (int k : order) {
      const auto at = middle_and_left(k);
      if (!at) continue;
      const auto& [p, left] = *at;
      for (double delta = from; delta > 2.0 * ptol && delta > best_delta; delta *= ratio) {
        const geom::Vec2 q = p + delta * left;
        if (region.classify(q, ptol) != Containment::kIn) continue;
        if (!on_left(q, ptol)) continue;
        if (!clear_of(q, 0.5 * delta) || !reached(p, left, delta)) continue;
        if (delta >= good) return q;
        best = q;
        best_delta = delta;
        break;
      }
    }
    return std::nullopt;
  };
  // A ring a few tolerances wide (between a cut and a trim of coaxial cylinders ten tolerances
  // apart) may hold no offset that keeps twice the tolerance from the segment and half the
  // offset from every curve: the point midway to the first curve the segment's normal meets,
  // if that is more than the tolerance from both.
  const auto midway = [&]() -> std::optional<geom::Vec2> {
    const double reach = 1e-2 * domain.diagonal();
    geom::CurveIntersectionOptions o;
    o.tolerance = kMidwayPrecision * ptol;
    for (int k : order) {
      const auto at = middle_and_left(k);
      if (!at) continue;
      const auto& [p, left] = *at;
      const geom::NurbsCurve2 normal = geom::line_segment<2>(p, p + reach * left);
      double nearest = reach;
      for (const geom::NurbsCurve2& other : curves) {
        for (const geom::CurveCrossing& x : geom::intersect(normal, other, o).crossings) {
          if (x.ta * reach > o.tolerance) nearest = std::min(nearest, x.ta * reach);  // not p itself
        }
      }
      const geom::Vec2 q = p + 0.5 * nearest * left;
      // The winding number calls points within about twice its tolerance of the cycle "on" it:
      // a point a ring's half width (a few ptol) from both sides is judged at a quarter of it.
      if (0.5 * nearest > ptol && region.classify(q, ptol) == Containment::kIn && on_left(q, kMidwayWinding * ptol) &&
          clear_of(q, ptol)) {
        return q;
      }
    }
    return std::nullopt;
  };
  if (const auto q = search(1e-2 * domain.diagonal(), 0.5)) return q;
  if (!best) search(kSliverOffsets * ptol, kSliverRatio);
  if (!best) return midway();
  return best;
}

// The fate of every face of the split domain, each classified by one point inside it.
std::vector<Fate> classify_faces(Operation op, bool first, const TrimmedPatch& patch, int index,
                                 const std::vector<Cycle>& cycles, const std::vector<geom::NurbsCurve2>& curves,
                                 const Solid& other_solid, const pmc::SolidClassifier& other,
                                 const std::vector<geom::Box3>& other_boxes, double tol, double ptol) {
  std::vector<Fate> fates;
  for (const Cycle& cycle : cycles) {
    const std::optional<geom::Vec2> q = face_point(patch, cycle, curves, ptol);
    if (!q) {
      const geom::Box2 box = cycle.loop.bounds();
      throw Error(ErrorCode::kNotConverged,
                  fmt::format("boolean: patch {} of {}: no point found inside a face of its split domain (a face "
                              "of {} segments in [{:.9g}, {:.9g}] x [{:.9g}, {:.9g}])",
                              index, first ? "A" : "B", cycle.loop.segments().size(), box.min.x(), box.max.x(),
                              box.min.y(), box.max.y()));
    }
    const geom::Vec3 point = patch.surface.evaluate((*q)[0], (*q)[1]);
    const std::optional<Where> where = locate(point, patch.outward_normal((*q)[0], (*q)[1]), other_solid, other, other_boxes, tol);
    if (!where) {
      throw Error(ErrorCode::kUnsupported,
                  fmt::format("boolean: patch {} of {} touches the other solid along an edge at ({:.9g}, {:.9g}, "
                              "{:.9g}): not handled yet",
                              index, first ? "A" : "B", point.x(), point.y(), point.z()));
    }
    fates.push_back(fate(op, first, *where));
  }
  return fates;
}

// The cuts whose two faces have different fates. A cut with one fate on both sides (the rim
// of a box standing on part of a face: A - B keeps A's face inside and outside it) is no edge
// of the result: kept, the face would be two pieces whose loops coincide along it. A cut's
// faces are the cycles on the two sides of each of its pieces; one that is in no cycle (pruned
// as dangling) stays as it is.
std::vector<bool> separating(std::size_t cuts, const std::vector<Cycle>& cycles, const std::vector<Fate>& fates) {
  std::map<std::pair<int, int>, std::vector<std::size_t>> sides;  // (cut, piece) -> cycles
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    for (std::size_t j = 0; j < cycles[i].cut.size(); ++j) {
      if (cycles[i].cut[j] >= 0) sides[{cycles[i].cut[j], cycles[i].piece[j]}].push_back(i);
    }
  }
  std::vector<bool> out(cuts, true), seen(cuts, false);
  for (const auto& [piece, on] : sides) {
    const auto k = static_cast<std::size_t>(piece.first);
    const bool needed = !(on.size() == 2 && fates[on[0]] == fates[on[1]]);
    out[k] = seen[k] ? out[k] || needed : needed;
    seen[k] = true;
  }
  return out;
}

// The kept pieces of one patch: its domain split by the cut curves, each face classified,
// faces of one fate on both sides of a cut merged.
void keep_pieces(Operation op, bool first, const TrimmedPatch& patch, int index,
                 const std::vector<geom::NurbsCurve2>& cuts, const std::vector<geom::NurbsCurve2>& along,
                 const std::vector<geom::Vec2>& extra_splits, const Solid& other_solid,
                 const pmc::SolidClassifier& other, const std::vector<geom::Box3>& other_boxes, double tol,
                 std::vector<TrimmedPatch>& out) {
  const double ptol = parametric_tolerance(patch.surface, kVertexReach * tol);
  // Curves along the trims split them where they end (there an edge of the other patch starts).
  std::vector<geom::Vec2> splits = extra_splits;
  for (const geom::NurbsCurve2& c : along) {
    splits.push_back(c.evaluate(c.first_param()));
    splits.push_back(c.evaluate(c.last_param()));
  }
  std::vector<geom::NurbsCurve2> trims;
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& s : node.loop.segments()) trims.push_back(s.curve);
  }
  const auto with_trims = [&](const std::vector<geom::NurbsCurve2>& c) {
    std::vector<geom::NurbsCurve2> all = c;
    all.insert(all.end(), trims.begin(), trims.end());
    return all;
  };
  std::vector<Cycle> cycles = arrange(patch, cuts, splits, ptol, kVertexReach * tol);
  std::vector<Fate> fates = classify_faces(op, first, patch, index, cycles, with_trims(cuts), other_solid, other, other_boxes, tol, ptol);
  const std::vector<bool> needed = separating(cuts.size(), cycles, fates);
  if (std::find(needed.begin(), needed.end(), false) != needed.end()) {
    std::vector<geom::NurbsCurve2> kept;
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      if (needed[k]) {
        kept.push_back(cuts[k]);
      } else {  // its ends stay vertices: the neighbouring patches split their edges there too
        splits.push_back(cuts[k].evaluate(cuts[k].first_param()));
        splits.push_back(cuts[k].evaluate(cuts[k].last_param()));
      }
    }
    cycles = arrange(patch, kept, splits, ptol, kVertexReach * tol);
    fates = classify_faces(op, first, patch, index, cycles, with_trims(kept), other_solid, other, other_boxes, tol, ptol);
  }
  std::vector<TrimLoop> keep_straight, keep_flipped;
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    switch (fates[i]) {
      case Fate::kDrop: break;
      case Fate::kKeep: keep_straight.push_back(cycles[i].loop); break;
      case Fate::kFlip: keep_flipped.push_back(cycles[i].loop); break;
    }
  }
  for (auto* loops : {&keep_straight, &keep_flipped}) {
    if (loops->empty()) continue;
    const bool flipped = loops == &keep_flipped;
    try {
      // One patch per connected face: the two pieces of a plate cut through are two solids'.
      for (CsgTree2D& face : region_faces(CsgTree2D::from_handedness(std::move(*loops), ptol), ptol)) {
        out.push_back({patch.surface, std::move(face), flipped ? !patch.reversed : patch.reversed});
      }
    } catch (const Error& e) {
      throw Error(e.code(), fmt::format("boolean: the kept faces of patch {} of {}: {}", index, first ? "A" : "B",
                                        e.what()));
    }
  }
}

// A hash of the solid's geometry: the order in which a symmetric operation takes its operands,
// so that A u B and B u A run the same computation and give the same bits.
std::uint64_t fingerprint(const Solid& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (const TrimmedPatch& p : s.patches()) {
    for (const geom::Vec4& c : p.surface.homogeneous_points()) {
      for (int k = 0; k < 4; ++k) mix(c[k]);
    }
    mix(p.reversed ? 1.0 : 0.0);
  }
  return h;
}

// The set operation needs closed solids: an edge with one use is a hole in the boundary.
void require_closed(const Solid& s, const char* name) {
  std::string open;
  int count = 0;
  for (std::size_t e = 0; e < s.edges().size(); ++e) {
    const Edge& edge = s.edges()[e];
    if (edge.degenerate || edge.uses.size() != 1) continue;
    if (++count <= kNamedOpenEdges) {
      const SegmentUse& u = edge.uses.front();
      open += fmt::format("{}edge {} (patch {} loop {} segment {})", open.empty() ? "" : ", ", e, u.patch, u.loop,
                          u.segment);
    }
  }
  if (count > 0) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("boolean: solid {} is not closed: {} open edge(s): {}{}", name, count, open,
                            count > kNamedOpenEdges ? ", ..." : ""));
  }
}

}  // namespace

std::string_view to_string(Operation op) {
  switch (op) {
    case Operation::kUnion: return "union";
    case Operation::kIntersection: return "intersection";
    case Operation::kDifference: return "difference";
  }
  return "union";
}

namespace {

// A result with an edge that only one face uses is open there: the pieces did not meet (a
// sliver the cuts missed, a cut a tolerance off its twin). A clear error, not a wrong solid.
void require_closed(const Model& result) {
  for (const Solid& solid : result.solids) {
    for (std::size_t e = 0; e < solid.edges().size(); ++e) {
      const Edge& edge = solid.edges()[e];
      if (edge.degenerate || edge.uses.size() != 1) continue;
      const SegmentUse& u = edge.uses.front();
      throw InvalidResult(fmt::format("boolean: the result is open: its edge {} (patch {} loop {} segment {}) has no twin",
                                      e, u.patch, u.loop, u.segment));
    }
  }
}

// Pieces linked within the vertex reach can still lie further apart than the tolerance (a cut
// a tolerance off the trim it was taken to run along): an error, not an invalid solid. Checked
// where it shows, cheaply: consecutive segments' ends, and each twin's middle on the other.
void require_joined(const Model& result, double tol) {
  const auto fail = [](const std::string& what) {
    throw InvalidResult("boolean: the result is not valid: " + what);
  };
  const auto at = [](const TrimmedPatch& p, const geom::Vec2& uv) { return p.surface.evaluate(uv.x(), uv.y()); };
  for (const Solid& solid : result.solids) {
    for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
      const TrimmedPatch& patch = solid.patch(p);
      for (int l = 0; l < patch.region.size(); ++l) {
        const auto& segments = patch.region.loop(l).segments();
        for (std::size_t k = 0; k < segments.size(); ++k) {
          const double gap = (at(patch, segments[k].end()) - at(patch, segments[(k + 1) % segments.size()].start())).norm();
          if (gap > tol) fail(fmt::format("patch {} loop {}: segment {} ends {:.3g} away from the next one", p, l, k, gap));
        }
      }
    }
    for (std::size_t e = 0; e < solid.edges().size(); ++e) {
      const Edge& edge = solid.edges()[e];
      if (edge.degenerate || edge.uses.size() != 2) continue;
      for (int side = 0; side < 2; ++side) {
        const SegmentUse& u = edge.uses[static_cast<std::size_t>(side)];
        const SegmentUse& v = edge.uses[static_cast<std::size_t>(1 - side)];
        const geom::NurbsCurve2& c = solid.segment(u).curve;
        const geom::Vec3 middle = at(solid.patch(u.patch), c.evaluate(0.5 * (c.first_param() + c.last_param())));
        const double d = nearest_on_trim(solid.patch(v.patch).surface, solid.segment(v).curve, middle).distance;
        if (d > tol) {
          fail(fmt::format("edge {}: the middle of patch {} loop {} segment {} is {:.3g} from its twin", e, u.patch,
                           u.loop, u.segment, d));
        }
      }
    }
  }
}

// One Boolean of two closed solids at the tolerance `tol`.
Model combine_at(Operation op, const Solid& first, const Solid& second, double tol, const BooleanOptions& options,
                 const Budget& budget, BooleanStats* stats) {
  const bool swap = op != Operation::kDifference && fingerprint(second) < fingerprint(first);
  const Solid& a = swap ? second : first;
  const Solid& b = swap ? first : second;
  std::vector<geom::Box3> boxes_a, boxes_b;
  for (const TrimmedPatch& p : a.patches()) boxes_a.push_back(geom::tight_box(p.surface));
  for (const TrimmedPatch& p : b.patches()) boxes_b.push_back(geom::tight_box(p.surface));
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < boxes_a.size(); ++i) {
    for (std::size_t j = 0; j < boxes_b.size(); ++j) {
      if (boxes_a[i].overlaps(boxes_b[j], tol)) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  std::vector<PatchCuts> found(pairs.size());
  // Each pair's failure is kept: faces that are neither one nor two at this tolerance make the
  // operation run again at a larger one, whatever another pair made of them (the cap circles of
  // coaxial cylinders one tolerance apart run within it of each other and exhaust the curve
  // intersection's bound).
  std::vector<std::optional<Error>> failed(pairs.size());
  const std::vector<TrimNeighbours> across_a = trim_neighbours(a), across_b = trim_neighbours(b);
  {
    std::optional<tbb::global_control> limit;
    if (options.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
    tbb::parallel_for(std::size_t{0}, pairs.size(), [&](std::size_t k) {
      const auto [i, j] = pairs[k];
      try {
        found[k] = cut_curves(a.patch(i), b.patch(j), tol, options.fit_tolerance, budget,
                              &across_a[static_cast<std::size_t>(i)], &across_b[static_cast<std::size_t>(j)]);
      } catch (const Error& e) {
        failed[k].emplace(e.code(), fmt::format("boolean: patch {} of A with patch {} of B: {}", i, j, e.what()));
      }
    });
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (found[k].unfitted) {
      throw InvalidResult(fmt::format("boolean: patch {} of A with patch {} of B: {}", pairs[k].first, pairs[k].second,
                                      *found[k].unfitted));
    }
    if (found[k].ambiguous_offset > 0.0) {
      throw InvalidResult(fmt::format("boolean: patch {} of A and patch {} of B run {:.3g} apart, between "
                                      "the tolerance ({:.3g}) and {} times it: neither one face nor two",
                                      pairs[k].first, pairs[k].second, found[k].ambiguous_offset, tol, kOffsetReach));
    }
  }
  for (const std::optional<Error>& e : failed) {
    if (e) throw *e;
  }
  Side sa{a, std::vector<std::vector<geom::NurbsCurve2>>(a.patches().size()),
          std::vector<std::vector<geom::NurbsCurve2>>(a.patches().size()),
          std::vector<std::vector<geom::Vec2>>(a.patches().size())};
  Side sb{b, std::vector<std::vector<geom::NurbsCurve2>>(b.patches().size()),
          std::vector<std::vector<geom::NurbsCurve2>>(b.patches().size()),
          std::vector<std::vector<geom::Vec2>>(b.patches().size())};
  BooleanStats s;
  s.patch_pairs = static_cast<int>(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    s.branches += found[k].branches;
    s.cuts += static_cast<int>(found[k].cuts.size());
    for (const CutCurve& c : found[k].cuts) {
      const auto i = static_cast<std::size_t>(pairs[k].first), j = static_cast<std::size_t>(pairs[k].second);
      (c.along_a ? sa.along[i] : sa.cuts[i]).push_back(c.on_a);
      (c.along_b ? sb.along[j] : sb.cuts[j]).push_back(c.on_b);
    }
  }
  s.tolerance = tol;
  if (stats) *stats = s;
  drop_repeated(a, sa, tol);
  drop_repeated(b, sb, tol);
  propagate_splits(a, sa, tol);
  propagate_splits(b, sb, tol);
  const pmc::SolidClassifier in_a(a, {tol}), in_b(b, {tol});
  std::vector<TrimmedPatch> patches;
  for (std::size_t i = 0; i < a.patches().size(); ++i) {
    budget.check("boolean: classifying the pieces");
    keep_pieces(op, true, a.patches()[i], static_cast<int>(i), sa.cuts[i], sa.along[i], sa.splits[i], b, in_b, boxes_b, tol,
                patches);
  }
  for (std::size_t j = 0; j < b.patches().size(); ++j) {
    budget.check("boolean: classifying the pieces");
    keep_pieces(op, false, b.patches()[j], static_cast<int>(j), sb.cuts[j], sb.along[j], sb.splits[j], a, in_a, boxes_a, tol,
                patches);
  }
  Model result;
  result.tolerance = tol;
  result.solids = assemble_solids(std::move(patches), kVertexReach * tol, tol);
  if (options.merge_coplanar_faces) {
    for (Solid& solid : result.solids) {
      solid = join_collinear_edges(merge_coplanar_faces(solid, tol, kVertexReach * tol), tol, kVertexReach * tol);
    }
  }
  require_closed(result);
  require_joined(result, tol);
  return result;
}

// Each retry doubles the tolerance.
constexpr double kToleranceGrowth = 2.0;

// Coordinates keep about 16 digits: a tolerance within a few hundred roundings of the largest
// coordinate leaves the SSI's marching and Newton steps nothing to resolve (a box and a
// cylinder 4e6 from the origin at 1e-7, 2.5e-14 of it, stalled; at 2e6, 5e-14, they passed).
// Such input is refused, naming the least tolerance its coordinates leave room for, as
// industrial kernels refuse models outside their size box.
constexpr double kLeastRelativeTolerance = 128 * std::numeric_limits<double>::epsilon();

void require_room_for(double tolerance, const Solid& first, const Solid& second) {
  double reach = 0.0;  // the largest coordinate of either solid's control points
  for (const Solid* s : {&first, &second}) {
    for (const TrimmedPatch& p : s->patches()) {
      const geom::Box3 box = geom::control_box(p.surface);
      reach = std::max({reach, box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff()});
    }
  }
  const double least = kLeastRelativeTolerance * reach;
  if (tolerance >= least) return;
  // Two digits, rounded up: the tolerance named must pass.
  const double unit = std::pow(10.0, std::floor(std::log10(least)) - 1.0);
  const double named = std::ceil(least / unit) * unit;
  throw Error(ErrorCode::kInvalidArgument,
              fmt::format("boolean: the solids' coordinates reach {:.3g}, where the tolerance {:.3g} is finer than "
                          "their digits allow; raise it to at least {:.2g} (brep boolean --fuzzy) or place the "
                          "solids nearer the origin",
                          reach, tolerance, named));
}

// One Boolean of two solids within the budget of the whole operation (a model's solids are
// united first, all on one budget), at the given tolerance or, where its result is not valid,
// at a grown one.
Model combine_within(Operation op, const Solid& first, const Solid& second, const BooleanOptions& options,
                     const Budget& budget, BooleanStats* stats) {
  require_closed(first, "A");
  require_closed(second, "B");
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance) || !(options.max_tolerance_growth >= 1.0) ||
      !std::isfinite(options.max_tolerance_growth)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("boolean: the tolerance ({}) must be positive and finite, and its growth ({}) finite and "
                            "at least 1",
                            options.tolerance, options.max_tolerance_growth));
  }
  if (!(options.fit_tolerance > 0.0 && options.fit_tolerance < 1.0)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("boolean: the fit tolerance ({}) must lie in (0, 1)", options.fit_tolerance));
  }
  require_room_for(options.tolerance, first, second);
  // Growth by powers of two (exact): at most log2(max_tolerance_growth) retries.
  for (double growth = 1.0;; growth *= kToleranceGrowth) {
    const double tol = growth * options.tolerance;
    try {
      return combine_at(op, first, second, tol, options, budget, stats);
    } catch (const InvalidResult& e) {
      if (growth * kToleranceGrowth > options.max_tolerance_growth) {
        if (growth == 1.0) throw;
        throw Error(e.code(), fmt::format("{} (at {:.3g}, after {:.3g} gave no valid result either)", e.what(), tol,
                                          options.tolerance));
      }
    }
  }
}

Solid unite_within(const Model& m, const BooleanOptions& options, const Budget& budget) {
  if (m.solids.empty()) throw Error(ErrorCode::kInvalidArgument, "boolean: the model has no closed solid");
  Solid acc = m.solids.front();
  for (std::size_t k = 1; k < m.solids.size(); ++k) {
    Model u = combine_within(Operation::kUnion, acc, m.solids[k], options, budget, nullptr);
    acc = merge_shells(u.solids, kVertexReach * u.tolerance);  // not empty: neither operand is
  }
  return acc;
}

Budget budget_of(const BooleanOptions& options) { return Budget::of(options.time_limit, options.memory_limit); }

}  // namespace

Model combine(Operation op, const Solid& a, const Solid& b, const BooleanOptions& options, BooleanStats* stats) {
  return combine_within(op, a, b, options, budget_of(options), stats);
}

Solid unite(const Model& m, const BooleanOptions& options) { return unite_within(m, options, budget_of(options)); }

Solid as_one_solid(const Model& result, const BooleanOptions& options) {
  if (result.solids.empty()) throw Error(ErrorCode::kInvalidArgument, "boolean: the result has no solid");
  if (result.solids.size() == 1) return result.solids.front();
  return merge_shells(result.solids, kVertexReach * options.tolerance);
}

Model combine(Operation op, const Model& a, const Model& b, const BooleanOptions& options, BooleanStats* stats) {
  const Budget budget = budget_of(options);
  Model result = combine_within(op, unite_within(a, options, budget), unite_within(b, options, budget), options,
                                budget, stats);
  result.length_unit = a.length_unit;
  return result;
}

}  // namespace brep::boolean
