#include "ssi/ssi.hpp"

#include <algorithm>
#include <cmath>

#include "ssi/branch_fit.hpp"
#include "ssi/contact.hpp"
#include "ssi/edge_crossings.hpp"
#include "ssi/march.hpp"
#include "ssi/pair_search.hpp"

namespace brep::ssi {

namespace {

// Seeds closer than this (x L) in 3D and on both domains are one seed.
constexpr double kSameSeed = 1e-9;
// Contact points closer than this (x L) are one node.
constexpr double kSameNode = 1e-7;
// A branch that stops at a contact attaches to a node this close (x L).
constexpr double kNodeReach = 1e-4;
// Branch ends this close (x L) on a seam continue each other.
constexpr double kSameEnd = 1e-8;

struct Seed {
  State x;
  SsiPoint at;
  bool used = false;
};

std::vector<Seed> merge_seeds(const SurfacePair& s, const std::vector<State>& states) {
  std::vector<Seed> seeds;
  for (const State& x : states) seeds.push_back({x, s.point(x), false});
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.at.point.x() < b.at.point.x(); });
  const double same = kSameSeed * s.size();
  std::vector<Seed> out;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    bool duplicate = false;
    for (std::size_t j = out.size(); j-- > 0;) {
      if (seeds[i].at.point.x() - out[j].at.point.x() > same) break;
      if ((seeds[i].at.point - out[j].at.point).norm() <= same &&
          (seeds[i].x - out[j].x).cwiseAbs().maxCoeff() <= 1e-6 * (s.high() - s.low()).maxCoeff()) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) out.push_back(seeds[i]);
  }
  // Boundary seeds first: a branch traced from its end is traced in one piece.
  std::stable_partition(out.begin(), out.end(),
                        [](const Seed& a) { return (a.at.flags & (kOnBoundaryA | kOnBoundaryB)) != 0; });
  return out;
}

State p_state(const SsiPoint& p) { return State(p.uv_a[0], p.uv_a[1], p.uv_b[0], p.uv_b[1]); }

double distance_to_segment(const Vec3& x, const Vec3& a, const Vec3& b, double& along) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  along = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + along * ab)).norm();
}

// Seeds on the traced branch are used up: within the chord's sagitta of a segment, and with
// parameters between the segment's ends on both surfaces.
void consume_seeds(const SurfacePair& s, const std::vector<SsiPoint>& points, const std::vector<double>& curvature,
                   bool closed, std::vector<Seed>& seeds) {
  const double slack = 100.0 * s.point_tolerance();
  const State span = s.high() - s.low();
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (Seed& seed : seeds) {
    if (seed.used) continue;
    for (std::size_t k = 0; k < segments && !seed.used; ++k) {
      const SsiPoint& p = points[k];
      const SsiPoint& q = points[(k + 1) % n];
      double along = 0.0;
      const double d = distance_to_segment(seed.at.point, p.point, q.point, along);
      const double h = (q.point - p.point).norm();
      const double kappa = std::max(curvature[k], curvature[(k + 1) % n]);
      if (d > 0.25 * h * h * kappa + slack) continue;
      // On the segment's parameters too, within the larger parameter change of each surface
      // (which also covers the bulge of the arc beyond its ends' box).
      const State mid = p_state(p) + along * (p_state(q) - p_state(p));
      const State delta = (p_state(q) - p_state(p)).cwiseAbs();
      const double reach_a = std::max(delta[0], delta[1]) + 1e-9 * std::max(span[0], span[1]);
      const double reach_b = std::max(delta[2], delta[3]) + 1e-9 * std::max(span[2], span[3]);
      const State off = (seed.x - mid).cwiseAbs();
      if (std::max(off[0], off[1]) <= reach_a && std::max(off[2], off[3]) <= reach_b) {
        seed.used = true;
      }
    }
  }
}

SsiBranch make_branch(const SurfacePair& s, const Trace& trace) {
  SsiBranch b;
  b.closed = trace.closed;
  b.start = trace.start;
  b.end = trace.end;
  for (const State& x : trace.states) b.points.push_back(s.point(x));
  return b;
}

void add_contact(const SurfacePair& s, const State& x, std::vector<SsiNode>& nodes) {
  const SsiPoint at = s.point(x);
  for (const SsiNode& n : nodes) {
    if ((n.at.point - at.point).norm() <= kSameNode * s.size()) return;
  }
  nodes.push_back({at, classify_contact(s, x), {}});
}

// Attaches contact ends to the nearest node and ends the branch exactly there.
void link_contacts(const SurfacePair& s, SsiResult& r) {
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    SsiBranch& b = r.branches[i];
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 ? b.start : b.end) != EndKind::kContact) continue;
      const SsiPoint& end = side == 0 ? b.points.front() : b.points.back();
      int best = -1;
      double best_d = kNodeReach * s.size();
      for (std::size_t k = 0; k < r.nodes.size(); ++k) {
        const double d = (r.nodes[k].at.point - end.point).norm();
        if (d <= best_d) {
          best_d = d;
          best = static_cast<int>(k);
        }
      }
      if (best < 0) continue;
      SsiNode& node = r.nodes[static_cast<std::size_t>(best)];
      node.branches.push_back(static_cast<int>(i));
      if (node.kind == SsiNode::Kind::kTangentPoint) node.kind = SsiNode::Kind::kCrossing;
      if (best_d > s.point_tolerance()) {
        if (side == 0) {
          b.points.insert(b.points.begin(), node.at);
        } else {
          b.points.push_back(node.at);
        }
      }
      (side == 0 ? b.start_node : b.end_node) = best;
    }
  }
}

void link_seams(const SurfacePair& s, SsiResult& r) {
  const double same = kSameEnd * s.size();
  auto end_point = [&](std::size_t i, int side) -> const Vec3& {
    return side == 0 ? r.branches[i].points.front().point : r.branches[i].points.back().point;
  };
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      SsiBranch& b = r.branches[i];
      if ((side == 0 ? b.start : b.end) != EndKind::kBoundary) continue;
      int& joins = side == 0 ? b.start_joins : b.end_joins;
      for (std::size_t k = 0; k < r.branches.size() && joins < 0; ++k) {
        const SsiBranch& o = r.branches[k];
        for (int other = 0; other < 2; ++other) {
          if (k == i && other == side) continue;
          if ((other == 0 ? o.start : o.end) != EndKind::kBoundary) continue;
          if ((end_point(k, other) - end_point(i, side)).norm() <= same) {
            joins = static_cast<int>(k);
            break;
          }
        }
      }
    }
  }
}

void mark_tangential(SsiBranch& b) {
  int first = -1;
  for (int k = 0; k <= static_cast<int>(b.points.size()); ++k) {
    const bool t = k < static_cast<int>(b.points.size()) && (b.points[static_cast<std::size_t>(k)].flags & kTangential);
    if (t && first < 0) first = k;
    if (!t && first >= 0) {
      b.tangential.emplace_back(first, k - 1);
      first = -1;
    }
  }
}

}  // namespace

SsiResult intersect(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const SsiOptions& options) {
  const SurfacePair s(a, b, options);
  SsiResult result;
  result.model_size = s.size();
  PieceTree ta(a), tb(b);
  const PairSearch pairs = search_pairs(s, ta, tb);
  result.stats.pairs = pairs.examined;
  result.stats.simple_pairs = static_cast<int>(pairs.simple.size());
  result.stats.contact_leaves = static_cast<int>(pairs.contact.size());

  std::vector<State> starts;
  for (const PiecePair& p : pairs.simple) pair_edge_crossings(s, ta.piece(p.a).patch, tb.piece(p.b).patch, starts);
  for (const PiecePair& p : pairs.contact) {
    const geom::BezierPatch& pa = ta.piece(p.a).patch;
    const geom::BezierPatch& pb = tb.piece(p.b).patch;
    pair_edge_crossings(s, pa, pb, starts);
    const std::optional<State> x = parallel_normals_point(s, pa, pb);
    if (!x) continue;
    const double gap = (a.evaluate((*x)[0], (*x)[1]) - b.evaluate((*x)[2], (*x)[3])).norm();
    if (gap <= 10.0 * s.point_tolerance()) {
      add_contact(s, *x, result.nodes);
      continue;
    }
    // A loop around this place would cross the iso-lines through it, on either surface.
    for (const PiecePair& q : pairs.contact) {
      if (q.a == p.a) {
        iso_line_crossings(s, pa, true, geom::Direction::kU, (*x)[0], tb.piece(q.b).patch, starts);
        iso_line_crossings(s, pa, true, geom::Direction::kV, (*x)[1], tb.piece(q.b).patch, starts);
      }
    }
  }
  for (const PiecePair& p : pairs.coincident) {
    const geom::BezierPatch& pa = ta.piece(p.a).patch;
    const geom::BezierPatch& pb = tb.piece(p.b).patch;
    CoincidentRegion region;
    region.rectangles_a.emplace_back(Vec2(pa.u0(), pa.v0()), Vec2(pa.u1(), pa.v1()));
    region.rectangles_b.emplace_back(Vec2(pb.u0(), pb.v0()), Vec2(pb.u1(), pb.v1()));
    const Vec2 ca(0.5 * (pa.u0() + pa.u1()), 0.5 * (pa.v0() + pa.v1()));
    const Vec2 cb(0.5 * (pb.u0() + pb.u1()), 0.5 * (pb.v0() + pb.v1()));
    region.same_orientation = a.normal(ca[0], ca[1]).dot(b.normal(cb[0], cb[1])) >= 0.0;
    result.regions.push_back(std::move(region));
  }

  std::vector<Seed> seeds = merge_seeds(s, starts);
  result.stats.seeds = static_cast<int>(seeds.size());
  for (Seed& seed : seeds) {
    if (seed.used) continue;
    seed.used = true;
    const Trace trace = trace_branch(s, seed.x);
    if (trace.states.size() < 2) continue;
    SsiBranch branch = make_branch(s, trace);
    consume_seeds(s, branch.points, trace.curvature, trace.closed, seeds);
    result.stats.points += static_cast<int>(branch.points.size());
    result.branches.push_back(std::move(branch));
  }
  link_contacts(s, result);
  link_seams(s, result);
  for (SsiBranch& branch : result.branches) {
    fit_branch(s, branch);
    mark_tangential(branch);
  }
  return result;
}

}  // namespace brep::ssi
