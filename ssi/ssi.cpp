#include "ssi/ssi.hpp"

#include <algorithm>
#include <cmath>

#include "geom/closest_point.hpp"
#include "ssi/branch_fit.hpp"
#include "ssi/contact.hpp"
#include "ssi/coplanar_planes.hpp"
#include "ssi/edge_crossings.hpp"
#include "ssi/march.hpp"
#include "ssi/offset_surfaces.hpp"
#include "ssi/pair_search.hpp"
#include "ssi/tangent_curve.hpp"

namespace brep::ssi {

namespace {

// Planes in one plane with less area in common than the square of this (x L) only touch.
constexpr double kCoplanarResolution = 1e-3;

// Seeds closer than this (x L) in 3D and on both domains are one seed.
constexpr double kSameSeed = 1e-9;
// Contact points closer than this (x L) are one node.
constexpr double kSameNode = 1e-7;
// A branch that stops at a contact attaches to a node this close (x L).
constexpr double kNodeReach = 1e-4;
// Branch ends this close (x L) on a seam continue each other.
constexpr double kSameEnd = 1e-8;
// Two tangent curves this close (x L) along the whole of one are one curve traced twice.
constexpr double kTangentCurveReach = 1e-5;
// Knots and weights of two surfaces this close (relative) are the same.
constexpr double kKnotAgreement = 1e-12;

struct Seed {
  State x;
  SsiPoint at;
  bool used = false;
};

std::vector<Seed> merge_seeds(const SurfacePair& s, const std::vector<State>& states) {
  std::vector<Seed> seeds;
  for (const State& x : states) {
    // Within the tolerance band of a tangency, "crossings" are noise: no branch starts there.
    // Nor at a pole, where a surface's parameters do not follow the curve.
    if (!s.on_pole(x) && !s.tangential(s.frame(x))) seeds.push_back({x, s.point(x), false});
  }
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

bool on_bound(const SurfacePair& s, const State& x, int i) {
  const double eps = 1e-12 * (s.high()[i] - s.low()[i]);
  return x[i] <= s.low()[i] + eps || x[i] >= s.high()[i] - eps;
}

// Seeds on the traced branch are used up: within the chord's sagitta of a segment, and with
// parameters between the segment's ends on both surfaces.
void consume_seeds(const SurfacePair& s, const std::vector<SsiPoint>& points, const std::vector<double>& curvature,
                   bool closed, bool modulo_periods, std::vector<Seed>& seeds) {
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
      const double d = distance_to_segment(seed.at.point, p.point, q.point, &along);
      const double h = (q.point - p.point).norm();
      const double kappa = std::max(curvature[k], curvature[(k + 1) % n]);
      if (d > 0.25 * h * h * kappa + slack) continue;
      // On the segment's parameters too, within the larger parameter change of each surface
      // (which also covers the bulge of the arc beyond its ends' box).
      const State mid = state_of(p) + along * (state_of(q) - state_of(p));
      const State delta = (state_of(q) - state_of(p)).cwiseAbs();
      const double reach_a = std::max(delta[0], delta[1]) + 1e-9 * std::max(span[0], span[1]);
      const double reach_b = std::max(delta[2], delta[3]) + 1e-9 * std::max(span[2], span[3]);
      State off = (seed.x - mid).cwiseAbs();
      // Across a seam the same point has two parameters a period apart: the same point to a
      // tangent curve along the seam, but two ends of different pieces to a transversal branch.
      // So is a branch that runs along the seam itself (both ends of the segment on it).
      for (int i = 0; i < 4; ++i) {
        if (!(s.period(i) > 0.0)) continue;
        const bool along_seam = on_bound(s, state_of(p), i) && on_bound(s, state_of(q), i);
        if (modulo_periods || along_seam) off[i] = std::min(off[i], std::abs(off[i] - s.period(i)));
      }
      if (std::max(off[0], off[1]) <= reach_a && std::max(off[2], off[3]) <= reach_b) {
        seed.used = true;
      }
    }
  }
}

// The states of a branch with each seam point on its neighbour's side of the seam, and each
// pole point's free parameter (anything there) taken from its neighbour along the branch: the
// pcurves then run on smoothly instead of jumping across the domain (a box face through a
// sphere's seam meridian and both its poles: points on the seam came out on either side).
std::vector<State> consistent_states(const SurfacePair& s, std::vector<State> x) {
  if (x.size() < 2) return x;
  for (std::size_t k = 1; k < x.size(); ++k) x[k] = s.copy_near(x[k], x[k - 1]);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const State& from = x[k == 0 ? 1 : k - 1];
    for (int slot = 0; slot < 4; ++slot) {
      if (s.on_pole(x[k], slot) && !s.on_pole(from, slot)) x[k][slot ^ 1] = from[slot ^ 1];
    }
  }
  return x;
}

SsiBranch make_branch(const SurfacePair& s, const Trace& trace) {
  SsiBranch b;
  b.closed = trace.closed;
  b.start = trace.start;
  b.end = trace.end;
  for (const State& x : consistent_states(s, trace.states)) b.points.push_back(s.point(x));
  return b;
}

double polyline_length(const SsiBranch& b) {
  double sum = 0.0;
  for (std::size_t k = 1; k < b.points.size(); ++k) sum += (b.points[k].point - b.points[k - 1].point).norm();
  return sum;
}

SsiNode::Kind add_contact(const SurfacePair& s, const State& x, std::vector<SsiNode>& nodes) {
  const SsiPoint at = s.point(x);
  for (const SsiNode& n : nodes) {
    if ((n.at.point - at.point).norm() <= kSameNode * s.size()) return n.kind;
  }
  nodes.push_back({at, classify_contact(s, x), {}});
  return nodes.back().kind;
}

// The distinct places in the leaf where the normals are parallel, from five starts.
std::vector<State> parallel_points(const SurfacePair& s, const geom::BezierPatch& pa, const geom::BezierPatch& pb) {
  std::vector<State> found;
  for (const auto& [fu, fv] : {std::pair{0.5, 0.5}, {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}}) {
    const std::optional<State> x = parallel_normals_point(s, pa, pb, fu, fv);
    if (!x) continue;
    const Vec3 p = s.a().evaluate((*x)[0], (*x)[1]);
    const bool seen = std::any_of(found.begin(), found.end(), [&](const State& y) {
      return (s.a().evaluate(y[0], y[1]) - p).norm() <= kSameNode * s.size();
    });
    if (!seen) found.push_back(*x);
  }
  return found;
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
        // The node's point with parameters next to the branch's end (across a seam the node
        // may carry the other copy of a parameter).
        SsiPoint at = node.at;
        at.uv_a = local_foot(s.a(), end.uv_a, at.point);
        at.uv_b = local_foot(s.b(), end.uv_b, at.point);
        if (side == 0) {
          b.points.insert(b.points.begin(), at);
        } else {
          b.points.push_back(at);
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

struct TracedCurve {
  SsiBranch branch;
  std::vector<double> curvature;  // at each point
};

// Whether every point of `inner` lies within `reach` of the curve through the points of
// `outer` (its chords, widened by their sagitta).
bool covered_by(const SsiBranch& inner, const TracedCurve& outer, double reach) {
  const std::vector<SsiPoint>& q = outer.branch.points;
  const std::size_t n = q.size();
  if (n < 2) return false;
  const std::size_t segments = outer.branch.closed ? n : n - 1;
  for (const SsiPoint& p : inner.points) {
    bool near = false;
    for (std::size_t k = 0; k < segments && !near; ++k) {
      const Vec3 &a = q[k].point, &b = q[(k + 1) % n].point;
      const double h = (b - a).norm();
      const double kappa = std::max(outer.curvature[k], outer.curvature[(k + 1) % n]);
      near = distance_to_segment(p.point, a, b) <= 0.25 * h * h * kappa + reach;
    }
    if (!near) return false;
  }
  return true;
}

// A tangent curve traced from two contacts whose first trace stopped short (at a seam, an
// edge) is traced twice over part of its length; the two copies differ by the curve's
// uncertainty across, about sqrt(tolerance x radius), far more than the tolerance, so the
// Boolean would see two cuts a sliver apart. The shorter copy goes.
void drop_covered(const SurfacePair& s, std::vector<TracedCurve>& tangent) {
  const double reach = kTangentCurveReach * s.size();
  std::vector<bool> gone(tangent.size(), false);
  for (std::size_t i = 0; i < tangent.size(); ++i) {
    for (std::size_t j = 0; j < tangent.size() && !gone[i]; ++j) {
      if (i == j || gone[j] || polyline_length(tangent[j].branch) < polyline_length(tangent[i].branch)) continue;
      gone[i] = covered_by(tangent[i].branch, tangent[j], reach);
    }
  }
  std::vector<TracedCurve> kept;
  for (std::size_t i = 0; i < tangent.size(); ++i) {
    if (!gone[i]) kept.push_back(std::move(tangent[i]));
  }
  tangent = std::move(kept);
}

// Tangent-curve contacts become tangential branches traced through them; the contacts they
// cover are no longer nodes.
void trace_tangent_curves(const SurfacePair& s, SsiResult& r) {
  std::vector<Seed> contacts;
  std::vector<SsiNode> kept;
  for (const SsiNode& n : r.nodes) {
    if (n.kind != SsiNode::Kind::kTangentContact) {
      kept.push_back(n);
      continue;
    }
    contacts.push_back({State(n.at.uv_a[0], n.at.uv_a[1], n.at.uv_b[0], n.at.uv_b[1]), n.at, false});
  }
  std::vector<TracedCurve> tangent;
  for (Seed& c : contacts) {
    if (c.used) continue;
    c.used = true;
    const Trace trace = trace_tangent_curve(s, c.x);
    SsiBranch branch = make_branch(s, trace);
    // A trace that goes nowhere (the surfaces touch at a point: both halves stop at once) is
    // the contact point itself.
    if (trace.states.size() < 2 || polyline_length(branch) <= 10.0 * s.point_tolerance()) {
      kept.push_back({c.at, SsiNode::Kind::kTangentContact, {}});
      continue;
    }
    for (SsiPoint& p : branch.points) p.flags |= kTangential;
    consume_seeds(s, branch.points, trace.curvature, trace.closed, true, contacts);
    tangent.push_back({std::move(branch), trace.curvature});
  }
  drop_covered(s, tangent);
  for (TracedCurve& c : tangent) {
    r.stats.points += static_cast<int>(c.branch.points.size());
    r.branches.push_back(std::move(c.branch));
  }
  r.nodes = std::move(kept);
}

// One region per orientation: the pieces of each surface that lie on the other.
void add_regions(const SurfacePair& s, const PieceTree& ta, const PieceTree& tb, const PairSearch& pairs,
                 std::vector<CoincidentRegion>& regions) {
  CoincidentRegion same, opposite;
  same.same_orientation = true;
  opposite.same_orientation = false;
  auto add = [&](const PieceTree& tree, int index, bool on_a) {
    const geom::BezierPatch& p = tree.piece(index).patch;
    const Vec2 c(0.5 * (p.u0() + p.u1()), 0.5 * (p.v0() + p.v1()));
    const Vec3 point = p.evaluate(c[0], c[1]);
    const geom::NurbsSurface& self = on_a ? s.a() : s.b();
    const geom::NurbsSurface& other = on_a ? s.b() : s.a();
    const geom::SurfaceProjection foot = geom::closest_point(other, point);
    const bool agree = self.normal(c[0], c[1]).dot(other.normal(foot.u, foot.v)) >= 0.0;
    CoincidentRegion& r = agree ? same : opposite;
    (on_a ? r.rectangles_a : r.rectangles_b).emplace_back(Vec2(p.u0(), p.v0()), Vec2(p.u1(), p.v1()));
  };
  for (int i : pairs.coincident_a) add(ta, i, true);
  for (int i : pairs.coincident_b) add(tb, i, false);
  for (CoincidentRegion* r : {&same, &opposite}) {
    if (!r->rectangles_a.empty() || !r->rectangles_b.empty()) regions.push_back(std::move(*r));
  }
}

// The same surface twice (a solid combined with itself or a copy): every point of one lies on
// the other, so the answer is one coincident region of both whole domains and no branch. The
// general search would march along the coincidence and jam.
bool same_surface(const geom::NurbsSurface& a, const geom::NurbsSurface& b, double point_tol) {
  if (a.degree_u() != b.degree_u() || a.degree_v() != b.degree_v() || a.count_u() != b.count_u() ||
      a.count_v() != b.count_v()) {
    return false;
  }
  const auto same_knots = [](const std::vector<double>& x, const std::vector<double>& y) {
    const double span = std::max(1.0, std::abs(x.back() - x.front()));
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (std::abs(x[k] - y[k]) > kKnotAgreement * span) return false;
    }
    return true;
  };
  if (!same_knots(a.knots_u(), b.knots_u()) || !same_knots(a.knots_v(), b.knots_v())) return false;
  const std::vector<geom::Vec4>& pa = a.homogeneous_points();
  const std::vector<geom::Vec4>& pb = b.homogeneous_points();
  for (std::size_t k = 0; k < pa.size(); ++k) {
    if (std::abs(pa[k][3] - pb[k][3]) > kKnotAgreement * std::abs(pa[k][3])) return false;
    if ((pa[k].head<3>() / pa[k][3] - pb[k].head<3>() / pb[k][3]).norm() > point_tol) return false;
  }
  return true;
}

std::pair<Vec2, Vec2> whole_domain(const geom::NurbsSurface& s) {
  return {Vec2(s.first_u(), s.first_v()), Vec2(s.last_u(), s.last_v())};
}

// The orientation where `on` lies on `other`, at the middle of its domain.
bool same_orientation(const geom::NurbsSurface& on, const geom::NurbsSurface& other) {
  const double u = 0.5 * (on.first_u() + on.last_u()), v = 0.5 * (on.first_v() + on.last_v());
  const geom::SurfaceProjection foot = geom::closest_point(other, on.evaluate(u, v));
  return on.normal(u, v).dot(other.normal(foot.u, foot.v)) >= 0.0;
}

CoincidentRegion whole_domains(const geom::NurbsSurface& a, const geom::NurbsSurface& b) {
  CoincidentRegion r;
  r.same_orientation = same_orientation(a, b);
  r.rectangles_a.push_back(whole_domain(a));
  r.rectangles_b.push_back(whole_domain(b));
  return r;
}

// One surface (or both) lying wholly on the other: its whole domain, and where its feet fell.
CoincidentRegion covered_domains(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const OffsetPair& o) {
  if (o.a_on_b && o.b_on_a) return whole_domains(a, b);
  CoincidentRegion r;
  r.same_orientation = o.a_on_b ? same_orientation(a, b) : same_orientation(b, a);
  r.rectangles_a.push_back(o.a_on_b ? whole_domain(a) : std::pair{o.feet_on_a.min, o.feet_on_a.max});
  r.rectangles_b.push_back(o.b_on_a ? whole_domain(b) : std::pair{o.feet_on_b.min, o.feet_on_b.max});
  return r;
}

}  // namespace

SsiResult intersect(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const SsiOptions& options) {
  const SurfacePair s(a, b, options);
  SsiResult result;
  result.model_size = s.size();
  if (same_surface(a, b, s.point_tolerance())) {
    result.regions.push_back(whole_domains(a, b));
    return result;
  }
  const OffsetPair offset = classify_offset(a, b, options.coincidence_distance,
                                            std::max(options.apart_distance, options.coincidence_distance), s.size());
  switch (offset.kind) {
    case OffsetKind::kGeneral: break;
    case OffsetKind::kCoincident: result.regions.push_back(covered_domains(a, b, offset)); return result;
    case OffsetKind::kApart: return result;
    case OffsetKind::kAmbiguous: result.ambiguous_offset = offset.distance; return result;
  }
  // Planes in one plane: a region or nothing (touching along an edge), never a curve.
  const std::optional<CoplanarPlanes> coplanar =
      coplanar_planes(a, b, std::max(options.coincidence_distance, s.point_tolerance()));
  const double resolution = kCoplanarResolution * s.size();
  if (coplanar && (!options.partial_regions || coplanar->common_area <= resolution * resolution)) return result;
  PieceTree ta(a), tb(b);
  const PairSearch pairs = search_pairs(s, ta, tb, coplanar.has_value());
  result.stats.pairs = pairs.examined;
  result.stats.simple_pairs = static_cast<int>(pairs.simple.size());
  result.stats.contact_leaves = static_cast<int>(pairs.contact.size());

  std::vector<State> starts;
  for (const PiecePair& p : pairs.simple) pair_edge_crossings(s, ta.piece(p.a).patch, tb.piece(p.b).patch, starts);
  for (const PiecePair& p : pairs.contact) {
    const geom::BezierPatch& pa = ta.piece(p.a).patch;
    const geom::BezierPatch& pb = tb.piece(p.b).patch;
    bool tangent_curve = false;
    for (const State& x : parallel_points(s, pa, pb)) {
      const double gap = (a.evaluate(x[0], x[1]) - b.evaluate(x[2], x[3])).norm();
      if (gap <= 10.0 * s.point_tolerance()) {
        tangent_curve |= add_contact(s, x, result.nodes) == SsiNode::Kind::kTangentContact;
        continue;
      }
      // A loop around this place would cross the iso-lines through it, on either surface.
      for (const PiecePair& q : pairs.contact) {
        if (q.a != p.a) continue;
        iso_line_crossings(s, pa, true, geom::Direction::kU, x[0], tb.piece(q.b).patch, starts);
        iso_line_crossings(s, pa, true, geom::Direction::kV, x[1], tb.piece(q.b).patch, starts);
      }
    }
    // Along a tangent curve every crossing of the leaf's edges is within the tolerance band:
    // the curve is traced as a whole, not from seeds.
    if (!tangent_curve) pair_edge_crossings(s, pa, pb, starts);
  }
  add_regions(s, ta, tb, pairs, result.regions);

  std::vector<Seed> seeds = merge_seeds(s, starts);
  result.stats.seeds = static_cast<int>(seeds.size());
  for (Seed& seed : seeds) {
    if (seed.used) continue;
    seed.used = true;
    const Trace trace = trace_branch(s, seed.x);
    if (trace.states.size() < 2) continue;
    SsiBranch branch = make_branch(s, trace);
    // A branch of no length is a touching point (at a pole, a corner), not a curve.
    if (polyline_length(branch) <= 10.0 * s.point_tolerance()) continue;
    consume_seeds(s, branch.points, trace.curvature, trace.closed, false, seeds);
    result.stats.points += static_cast<int>(branch.points.size());
    result.branches.push_back(std::move(branch));
  }
  trace_tangent_curves(s, result);
  link_contacts(s, result);
  link_seams(s, result);
  for (SsiBranch& branch : result.branches) {
    // A branch of tangential points only is a tangent curve: its points solve another system.
    const bool tangent_curve = std::all_of(branch.points.begin(), branch.points.end(),
                                           [](const SsiPoint& p) { return (p.flags & kTangential) != 0; });
    if (tangent_curve) {
      fit_branch(s, branch, [&](const State& x0, const Constraint& c) { return correct_on_tangent_curve(s, x0, c); });
      for (SsiPoint& p : branch.points) p.flags |= kTangential;
    } else {
      fit_branch(s, branch, [&](const State& x0, const Constraint& c) { return s.correct(x0, c); });
    }
    mark_tangential(branch);
  }
  return result;
}

}  // namespace brep::ssi
