#include "boolean/arrangement.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"

namespace brep::boolean {

namespace {

using geom::NurbsCurve2;
using geom::Vec2;

// How far along a cut curve (fraction of its parameter range) its direction at an end is taken.
constexpr double kChordFraction = 1e-3;
// Ends this many parametric tolerances apart may still be one vertex, when they are in 3D.
constexpr double kNearInDomain = 100.0;

struct DirectedEdge {
  NurbsCurve2 curve;  // oriented as traversed
  bool cut = false;
  int cut_index = -1, piece = -1;  // of the cut curve it is a piece of
  int from = -1, to = -1;
  int twin = -1;       // the same cut curve the other way
  double angle = 0.0;  // of the departure direction at `from`
  bool used = false;
};

// Ends within the parametric tolerance are one vertex; so are ends that are one point in 3D
// (within `reach`) and close in the domain: near a cone's apex or a sphere's pole a surface
// moves little with u, and the parametric tolerance, taken at the surface's fastest, is far
// tighter there than the 3D one. Not across a seam: its two sides are a domain apart.
class Vertices {
 public:
  Vertices(const geom::NurbsSurface& surface, double ptol, double reach)
      : surface_(surface), ptol_(ptol), reach_(reach) {}
  int at(const Vec2& p) {
    const geom::Vec3 x = surface_.evaluate(p.x(), p.y());
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d = (points_[i] - p).norm();
      if (d <= ptol_ || (d <= kNearInDomain * ptol_ && (images_[i] - x).norm() <= reach_)) return static_cast<int>(i);
    }
    points_.push_back(p);
    images_.push_back(x);
    return static_cast<int>(points_.size()) - 1;
  }

 private:
  const geom::NurbsSurface& surface_;
  double ptol_, reach_;
  std::vector<Vec2> points_;
  std::vector<geom::Vec3> images_;
};

// The direction a curve leaves an end in (looking along it from that end). Trims are exact:
// their tangent (or, where degenerate, the chord to a point a little way along). Cut curves
// are fitted, and their end spans can be tiny and loose (a branch ended exactly on a crossing
// point by one short extra span): the chord to a point a little way along.
Vec2 end_direction(const NurbsCurve2& c, bool at_start, bool cut) {
  const double a = c.first_param(), b = c.last_param();
  const double t = at_start ? a : b, sign = at_start ? 1.0 : -1.0;
  if (!cut) {
    const Vec2 d = sign * c.derivative(t, 1);
    if (d.norm() > 0.0) return d;
  }
  return c.evaluate(t + sign * kChordFraction * (b - a)) - c.evaluate(t);
}

// The curve (a trim segment, or a cut another one ends on) cut at the parameters of the cut
// ends that lie on it.
std::vector<NurbsCurve2> split_at(const NurbsCurve2& c, const std::vector<Vec2>& ends, double ptol) {
  std::vector<double> at;
  const double span = c.last_param() - c.first_param();
  const geom::Box2 box = geom::control_box(c);
  std::optional<geom::CurveProjector<2>> projector;
  for (const Vec2& p : ends) {
    if (box.squared_distance(p) > ptol * ptol) continue;
    if (!projector) projector.emplace(c);
    const geom::CurveProjection<2> q = projector->closest_point(p);
    if (q.distance > ptol) continue;
    if (q.u <= c.first_param() + 1e-12 * span || q.u >= c.last_param() - 1e-12 * span) continue;
    at.push_back(q.u);
  }
  std::sort(at.begin(), at.end());
  std::vector<NurbsCurve2> pieces;
  double start = c.first_param();
  const Vec2 end = c.evaluate(c.last_param());
  for (double u : at) {
    // Points within the tolerance of each other or of an end are one vertex: no sliver pieces.
    const Vec2 p = c.evaluate(u);
    if (u - start <= 1e-12 * span || (p - c.evaluate(start)).norm() <= ptol || (p - end).norm() <= ptol) continue;
    pieces.push_back(geom::segment(c, start, u));
    start = u;
  }
  pieces.push_back(start == c.first_param() ? c : geom::segment(c, start, c.last_param()));
  return pieces;
}

// A cut with an end that meets nothing (a tangent line touching a face inside it, whose ends
// are where the other solid's caps touch the face at single points) bounds no face: dropped,
// repeatedly, as the cuts it leaves dangling. Marked used so that no cycle starts on it.
void prune_dangling_cuts(std::vector<DirectedEdge>& edges) {
  for (bool changed = true; changed;) {
    changed = false;
    std::map<int, int> degree;  // undirected: each trim piece and each cut (both copies) once
    for (const DirectedEdge& e : edges) {
      if (e.used || (e.cut && e.twin < 0)) continue;
      if (e.cut && &e > &edges[static_cast<std::size_t>(e.twin)]) continue;
      ++degree[e.from];
      ++degree[e.to];
    }
    for (DirectedEdge& e : edges) {
      if (e.used || !e.cut) continue;
      if (degree[e.from] == 1 || degree[e.to] == 1) {
        e.used = true;
        edges[static_cast<std::size_t>(e.twin)].used = true;
        changed = true;
      }
    }
  }
}

// Whether the piece runs along a cut piece already placed, between the same two ends (either
// way) and within `ptol` at its middle. Cuts of two faces of the other solid that meet along
// an edge lying in this face both run along that edge: split at each other's ends, they
// share the stretch between, which bounds no face (the walk round such a two-edge "face" took
// the wrong one of two equal departures and left a curve unclosed).
bool repeats_a_piece(const NurbsCurve2& piece, const std::vector<DirectedEdge>& edges, double ptol) {
  const Vec2 a = piece.evaluate(piece.first_param()), b = piece.evaluate(piece.last_param());
  const Vec2 mid = piece.evaluate(0.5 * (piece.first_param() + piece.last_param()));
  for (const DirectedEdge& e : edges) {
    if (!e.cut) continue;
    const Vec2 p = e.curve.evaluate(e.curve.first_param()), q = e.curve.evaluate(e.curve.last_param());
    if ((p - a).norm() > ptol || (q - b).norm() > ptol) continue;  // each piece's two directions are placed
    if (geom::closest_point(e.curve, mid).distance <= ptol) return true;
  }
  return false;
}

}  // namespace

std::vector<Cycle> arrange(const TrimmedPatch& patch, const std::vector<NurbsCurve2>& cuts,
                           const std::vector<Vec2>& splits, double ptol, double reach) {
  std::vector<Cycle> cycles;
  std::vector<Vec2> ends = splits;
  std::vector<int> open;
  for (int k = 0; k < static_cast<int>(cuts.size()); ++k) {
    const NurbsCurve2& c = cuts[static_cast<std::size_t>(k)];
    const Vec2 a = c.evaluate(c.first_param()), b = c.evaluate(c.last_param());
    if ((a - b).norm() <= ptol) {
      // A closed cut: the boundary of the disc it encloses and a hole in the face around it.
      Cycle inner{TrimLoop({TrimSegment{c, {}}}), {true}, {k}, {0}};
      Cycle outer{inner.loop.reversed(), {true}, {k}, {0}};
      cycles.push_back(std::move(inner));
      cycles.push_back(std::move(outer));
      continue;
    }
    ends.push_back(a);
    ends.push_back(b);
    open.push_back(k);
  }
  Vertices vertices(patch.surface, ptol, reach);
  std::vector<DirectedEdge> edges;
  auto add = [&](NurbsCurve2 curve, bool cut, int cut_index = -1, int piece = -1) {
    DirectedEdge e{std::move(curve), cut, cut_index, piece};
    e.from = vertices.at(e.curve.evaluate(e.curve.first_param()));
    e.to = vertices.at(e.curve.evaluate(e.curve.last_param()));
    const Vec2 d = end_direction(e.curve, true, cut);
    e.angle = std::atan2(d.y(), d.x());
    edges.push_back(std::move(e));
  };
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& s : node.loop.segments()) {
      for (NurbsCurve2& piece : split_at(s.curve, ends, ptol)) add(std::move(piece), false);
    }
  }
  // A cut that another one ends on inside it (a T: the other solid's edge ends there on a face
  // of this one) is split there; left whole, the other one dangled and its face was lost.
  for (const int k : open) {
    std::vector<NurbsCurve2> pieces = split_at(cuts[static_cast<std::size_t>(k)], ends, ptol);
    for (int j = 0; j < static_cast<int>(pieces.size()); ++j) {
      if (repeats_a_piece(pieces[static_cast<std::size_t>(j)], edges, ptol)) continue;
      NurbsCurve2 back = geom::reversed(pieces[static_cast<std::size_t>(j)]);
      add(std::move(pieces[static_cast<std::size_t>(j)]), true, k, j);
      add(std::move(back), true, k, j);
      const int n = static_cast<int>(edges.size());
      edges[static_cast<std::size_t>(n - 2)].twin = n - 1;
      edges[static_cast<std::size_t>(n - 1)].twin = n - 2;
    }
  }
  prune_dangling_cuts(edges);
  // Faces on the left: arriving at a vertex, leave by the first edge clockwise from the way back.
  std::vector<std::vector<int>> outgoing;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].used) continue;  // pruned
    const auto v = static_cast<std::size_t>(edges[i].from);
    if (outgoing.size() <= v) outgoing.resize(v + 1);
    outgoing[v].push_back(static_cast<int>(i));
  }
  const double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (edges[start].used) continue;
    Cycle cycle;
    std::vector<TrimSegment> segments;
    int e = static_cast<int>(start);
    for (std::size_t guard = 0; guard <= edges.size(); ++guard) {
      DirectedEdge& cur = edges[static_cast<std::size_t>(e)];
      if (cur.used) break;
      cur.used = true;
      segments.push_back({cur.curve, {}});
      cycle.is_cut.push_back(cur.cut);
      cycle.cut.push_back(cur.cut_index);
      cycle.piece.push_back(cur.piece);
      const Vec2 back = end_direction(cur.curve, false, cur.cut);
      const double back_angle = std::atan2(back.y(), back.x());
      const auto v = static_cast<std::size_t>(cur.to);
      if (v >= outgoing.size() || outgoing[v].empty()) {
        throw Error(ErrorCode::kNotConverged, fmt::format("boolean: a curve ends at ({:.9g}, {:.9g}) in the domain "
                                                          "without meeting a trim or another curve",
                                                          cur.curve.evaluate(cur.curve.last_param()).x(),
                                                          cur.curve.evaluate(cur.curve.last_param()).y()));
      }
      int best = -1;
      double best_turn = 0.0;
      for (int o : outgoing[v]) {
        // Clockwise angle from the way back to this edge's departure, in (0, 2 pi].
        // Going back the way it came (the cut's twin) only when nothing else leaves here: its
        // direction equals the way back only up to rounding.
        double turn = o == cur.twin ? two_pi : std::fmod(back_angle - edges[static_cast<std::size_t>(o)].angle, two_pi);
        if (turn <= 0.0) turn += two_pi;
        if (best < 0 || turn < best_turn) {
          best = o;
          best_turn = turn;
        }
      }
      e = best;
      if (e == static_cast<int>(start)) break;
    }
    cycle.loop = TrimLoop(std::move(segments));
    cycles.push_back(std::move(cycle));
  }
  return cycles;
}

}  // namespace brep::boolean
