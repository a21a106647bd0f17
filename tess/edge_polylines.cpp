#include "tess/edge_polylines.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "geom/segment_distance.hpp"
#include "tess/parallel_for_each.hpp"

namespace brep::tess {

namespace {

using geom::distance_to_segment;
using geom::Vec2;
using geom::Vec3;

// The segments that share one polyline: an edge's uses, or a segment that has no edge.
struct EdgeGroup {
  std::vector<SegmentUse> uses;
  bool degenerate = false;
};

// A trim segment seen in 3D: its curve on its patch's surface.
struct CurveOnPatch {
  const geom::NurbsCurve2* curve = nullptr;
  const geom::NurbsSurface* surface = nullptr;

  Vec2 uv(double t) const { return curve->evaluate(t); }
  Vec3 point(double t) const {
    const Vec2 p = uv(t);
    return surface->evaluate(p.x(), p.y());
  }
  Vec3 normal(double t) const {
    const Vec2 p = uv(t);
    return surface->normal(p.x(), p.y());
  }
  Vec3 tangent(double t) const {
    const Vec2 c = uv(t);
    const Vec2 dc = curve->derivative(t, 1);
    const geom::SurfaceD1 s = surface->evaluate_d1(c.x(), c.y());
    return s.du * dc.x() + s.dv * dc.y();
  }
  // The parameter in [lo, hi] of the point nearest p, by Gauss-Newton from `start`.
  double project(const Vec3& p, double start, double lo, double hi) const {
    double t = start;
    for (int iteration = 0; iteration < 24; ++iteration) {
      const Vec2 c = uv(t);
      const Vec2 dc = curve->derivative(t, 1);
      const geom::SurfaceD1 s = surface->evaluate_d1(c.x(), c.y());
      const Vec3 tangent = s.du * dc.x() + s.dv * dc.y();
      const double speed2 = tangent.squaredNorm();
      if (!(speed2 > 0.0)) break;
      const double step = -(s.point - p).dot(tangent) / speed2;
      const double next = std::clamp(t + step, lo, hi);
      if (std::abs(next - t) <= 1e-15 * (std::abs(hi - lo) + std::abs(t))) {
        t = next;
        break;
      }
      t = next;
    }
    return t;
  }
};

CurveOnPatch curve_of(const Solid& solid, const SegmentUse& use) {
  return {&solid.segment(use).curve, &solid.patch(use.patch).surface};
}

double angle_between(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The distinct knots of a curve in its domain: its Bezier breaks.
std::vector<double> breaks(const geom::NurbsCurve2& c) {
  std::vector<double> out;
  for (double k : c.knots()) {
    if (k < c.first_param() || k > c.last_param()) continue;
    if (out.empty() || k > out.back()) out.push_back(k);
  }
  return out;
}

// One polyline vertex: the parameter on each use of the group and the 3D point.
struct Sample {
  std::vector<double> params;
  Vec3 point;
  std::vector<Vec3> normals;
};

struct GroupPolyline {
  std::vector<Sample> samples;  // in the first use's direction
  bool collapsed = true;        // for a degenerate edge: all samples are one mesh vertex
  std::vector<bool> reversed;   // per use: runs against the first use
};

// Bounds the polyline of one edge whatever its curves do.
constexpr std::size_t kMaxSamples = 200'000;

// Arc length along a curve on a patch, tabulated densely: the uses of one edge trace the same
// 3D curve under unrelated parametrisations, and equal fractions of arc length pair their
// points robustly (a projection alone can fall into the wrong local minimum).
class ArcLengthTable {
 public:
  explicit ArcLengthTable(const CurveOnPatch& c) {
    const std::vector<double> b = breaks(*c.curve);
    constexpr int kPerPiece = 32;
    params_.push_back(b.front());
    lengths_.push_back(0.0);
    Vec3 previous = c.point(b.front());
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      for (int k = 1; k <= kPerPiece; ++k) {
        const double t = b[i] + (b[i + 1] - b[i]) * k / kPerPiece;
        const Vec3 p = c.point(t);
        params_.push_back(t);
        lengths_.push_back(lengths_.back() + (p - previous).norm());
        previous = p;
      }
    }
  }
  double fraction_at(double t) const {
    const std::size_t i = segment_of(params_, t);
    const double w = params_[i + 1] > params_[i] ? (t - params_[i]) / (params_[i + 1] - params_[i]) : 0.0;
    return total() > 0.0 ? (lengths_[i] + w * (lengths_[i + 1] - lengths_[i])) / total() : 0.0;
  }
  double param_at(double fraction) const {
    const double l = std::clamp(fraction, 0.0, 1.0) * total();
    const std::size_t i = segment_of(lengths_, l);
    const double w = lengths_[i + 1] > lengths_[i] ? (l - lengths_[i]) / (lengths_[i + 1] - lengths_[i]) : 0.0;
    return params_[i] + w * (params_[i + 1] - params_[i]);
  }
  // The table's parameters one step either side of the fraction.
  std::pair<double, double> bracket(double fraction) const {
    const std::size_t i = segment_of(lengths_, std::clamp(fraction, 0.0, 1.0) * total());
    return {params_[i == 0 ? 0 : i - 1], params_[std::min(i + 2, params_.size() - 1)]};
  }

 private:
  double total() const { return lengths_.back(); }
  // The index i of the table interval [x_i, x_i+1] holding x.
  static std::size_t segment_of(const std::vector<double>& xs, double x) {
    const auto it = std::upper_bound(xs.begin(), xs.end(), x);
    const std::size_t i = it == xs.begin() ? 0 : static_cast<std::size_t>(it - xs.begin()) - 1;
    return std::min(i, xs.size() - 2);
  }
  std::vector<double> params_;
  std::vector<double> lengths_;
};

// Whether b traverses a's image the other way. The ends decide for an open edge; for a closed
// one (both ends at one point) the tangents at the common start do.
bool runs_against(const CurveOnPatch& a, const CurveOnPatch& b) {
  const geom::NurbsCurve2& ca = *a.curve;
  const geom::NurbsCurve2& cb = *b.curve;
  const Vec3 sa = a.point(ca.first_param()), ea = a.point(ca.last_param());
  const Vec3 sb = b.point(cb.first_param()), eb = b.point(cb.last_param());
  const double opposite = (sa - eb).norm() + (ea - sb).norm();
  const double same = (sa - sb).norm() + (ea - eb).norm();
  const double length = (a.point(0.5 * (ca.first_param() + ca.last_param())) - sa).norm();
  if (std::abs(opposite - same) > 1e-3 * length) return opposite < same;
  const Vec3 ta = a.tangent(ca.first_param());
  const Vec3 tb = (sa - sb).norm() <= (sa - eb).norm() ? b.tangent(cb.first_param()) : b.tangent(cb.last_param());
  return ta.dot(tb) < 0.0;
}

class GroupDiscretizer {
 public:
  GroupDiscretizer(const Solid& solid, const EdgeGroup& group, double chord, double angle)
      : group_(group), chord_(chord), angle_(angle) {
    for (const SegmentUse& use : group.uses) {
      curves_.push_back(curve_of(solid, use));
      lengths_.emplace_back(curves_.back());
    }
  }

  GroupPolyline run() {
    GroupPolyline out;
    const geom::NurbsCurve2& c0 = *curves_[0].curve;
    out.reversed.push_back(false);
    for (std::size_t k = 1; k < curves_.size(); ++k) out.reversed.push_back(runs_against(curves_[0], curves_[k]));
    reversed_ = out.reversed;
    std::vector<double> ts = breaks(c0);
    if (group_.degenerate) {
      // One 3D point: spread parameters evenly so that the domain polygon has room.
      const int pieces = std::max(4, 4 * (static_cast<int>(ts.size()) - 1));
      double spread = 0.0;
      for (int i = 0; i <= pieces; ++i) {
        const double t = c0.first_param() + (c0.last_param() - c0.first_param()) * i / pieces;
        out.samples.push_back(sample_at_first(t));
        spread = std::max(spread, (out.samples.back().point - out.samples.front().point).norm());
      }
      // An edge marked degenerate whose image is not a point (a defect of the input) is
      // meshed as the curve it is.
      if (spread <= chord_) return out;
      out.samples.clear();
      out.collapsed = false;
    }
    ts = split_at_surface_spans(ts);
    // A closed curve needs three intervals before any test can see its shape.
    const bool closed = (curves_[0].point(ts.front()) - curves_[0].point(ts.back())).norm() <= chord_;
    if (closed && ts.size() < 4) {
      std::vector<double> dense;
      const int pieces = 3 * static_cast<int>(ts.size() - 1);
      for (int i = 0; i <= pieces; ++i) dense.push_back(c0.first_param() + (c0.last_param() - c0.first_param()) * i / pieces);
      ts = dense;
    }
    Sample a = sample_at_first(ts.front());
    out.samples.push_back(a);
    for (std::size_t i = 1; i < ts.size(); ++i) {
      Sample b = sample_at_first(ts[i]);
      // A curved edge of one interval would be its chord, and two such edges between the
      // same vertices (the sides of a lens) would be one mesh edge of four triangles.
      if (ts.size() == 2) {
        const Sample m = sample_at_first(0.5 * (ts[0] + ts[1]), &a, &b);
        if (distance_to_segment(m.point, a.point, b.point) > 1e-9 * (b.point - a.point).norm()) {
          subdivide(a, m, 1, out.samples);
          out.samples.push_back(m);
          a = m;
        }
      }
      subdivide(a, b, 0, out.samples);
      out.samples.push_back(b);
      a = b;
    }
    return out;
  }

 private:
  // The image of a curve is smooth only between the surface's knot lines; bisection by
  // midpoints can miss a bump of a finely knotted surface (a terrain) that a whole interval
  // steps over. So every piece starts with as many intervals as knot spans its domain box
  // covers on any use's surface.
  std::vector<double> split_at_surface_spans(const std::vector<double>& ts) const {
    std::size_t spans = 0;
    for (const CurveOnPatch& c : curves_) spans = std::max(spans, spans_covered(c, c.curve->first_param(), c.curve->last_param()));
    const std::size_t pieces = ts.size() - 1;
    std::vector<double> out{ts.front()};
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const std::size_t own = spans_covered(curves_[0], ts[i], ts[i + 1]);
      const std::size_t n = std::clamp<std::size_t>(std::max(own, (spans + pieces - 1) / pieces), 1, 512);
      for (std::size_t k = 1; k <= n; ++k) out.push_back(ts[i] + (ts[i + 1] - ts[i]) * static_cast<double>(k) / static_cast<double>(n));
    }
    return out;
  }
  static std::size_t spans_covered(const CurveOnPatch& c, double from, double to) {
    geom::Box2 box;
    for (int k = 0; k <= 8; ++k) box.extend(c.uv(from + (to - from) * k / 8.0));
    auto count = [](const std::vector<double>& knots, double lo, double hi) {
      std::size_t n = 1;
      for (std::size_t i = 1; i < knots.size(); ++i) {
        if (knots[i] > knots[i - 1] && knots[i] > lo && knots[i] < hi) ++n;
      }
      return n;
    };
    return count(c.surface->knots_u(), box.min.x(), box.max.x()) + count(c.surface->knots_v(), box.min.y(), box.max.y()) - 1;
  }

  // A sample at t on the first use; on the others, the parameter at the same fraction of
  // arc length, polished by Gauss-Newton within the neighbouring table steps (and within
  // [lo, hi] of each, when given).
  Sample sample_at_first(double t, const Sample* lo = nullptr, const Sample* hi = nullptr) const {
    Sample s;
    s.params.push_back(t);
    s.point = curves_[0].point(t);
    s.normals.push_back(curves_[0].normal(t));
    const double fraction = lengths_[0].fraction_at(t);
    for (std::size_t k = 1; k < curves_.size(); ++k) {
      const ArcLengthTable& table = lengths_[k];
      const double f = reversed_[k] ? 1.0 - fraction : fraction;
      auto [from, to] = table.bracket(f);
      if (lo && hi) {
        const double a = std::min(lo->params[k], hi->params[k]), b = std::max(lo->params[k], hi->params[k]);
        from = std::clamp(from, a, b);
        to = std::clamp(to, a, b);
      }
      double p = std::clamp(table.param_at(f), from, to);
      if (fraction > 0.0 && fraction < 1.0) p = curves_[k].project(s.point, p, from, to);
      s.params.push_back(p);
      s.normals.push_back(curves_[k].normal(p));
    }
    return s;
  }

  bool acceptable(const Sample& a, const Sample& b, const Vec3& mid0) const {
    // Far shorter than the tolerance: nothing a finer polyline could show (a normal that
    // turns faster, at an apex, is the surface's, not the polyline's).
    const double tiny = 1e-2 * chord_;
    if ((b.point - a.point).norm() <= tiny && (mid0 - a.point).norm() <= tiny) return true;
    if (distance_to_segment(mid0, a.point, b.point) > chord_) return false;
    if (angle_between(mid0 - a.point, b.point - mid0) > angle_) return false;
    for (std::size_t k = 0; k < curves_.size(); ++k) {
      if (angle_between(a.normals[k], b.normals[k]) > angle_) return false;
      if (k == 0) continue;
      const Vec3 mid = curves_[k].point(0.5 * (a.params[k] + b.params[k]));
      if (distance_to_segment(mid, a.point, b.point) > chord_) return false;
    }
    return true;
  }

  void subdivide(const Sample& a, const Sample& b, int depth, std::vector<Sample>& out) const {
    const double tm = 0.5 * (a.params[0] + b.params[0]);
    const Vec3 mid0 = curves_[0].point(tm);
    // Depth 30 halves a parameter interval below 1e-9 of itself: far below any tolerance.
    if (depth >= 30 || out.size() >= kMaxSamples || acceptable(a, b, mid0)) return;
    Sample m = sample_at_first(tm, &a, &b);
    subdivide(a, m, depth + 1, out);
    out.push_back(m);
    subdivide(m, b, depth + 1, out);
  }

  const EdgeGroup& group_;
  std::vector<CurveOnPatch> curves_;
  std::vector<ArcLengthTable> lengths_;
  std::vector<bool> reversed_;
  double chord_;
  double angle_;
};

// Union-find over segment ends, so that the ends meeting at one B-rep vertex get one mesh
// vertex, from topology alone (no distance threshold).
class VertexClasses {
 public:
  int add() {
    parent_.push_back(static_cast<int>(parent_.size()));
    return parent_.back();
  }
  int find(int x) {
    while (parent_[static_cast<std::size_t>(x)] != x) {
      parent_[static_cast<std::size_t>(x)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(x)])];
      x = parent_[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

std::vector<EdgeGroup> edge_groups(const Solid& solid) {
  std::vector<EdgeGroup> groups;
  for (const Edge& e : solid.edges()) {
    if (e.uses.empty()) continue;
    groups.push_back({e.uses, e.degenerate});
  }
  for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
    const CsgTree2D& region = solid.patch(p).region;
    for (int l = 0; l < region.size(); ++l) {
      for (int s = 0; s < region.loop(l).size(); ++s) {
        const EdgeId id = region.loop(l).segments()[static_cast<std::size_t>(s)].edge;
        if (!id.valid() || id.index >= static_cast<int>(solid.edges().size())) groups.push_back({{SegmentUse{p, l, s}}, false});
      }
    }
  }
  return groups;
}

}  // namespace

SolidBoundary discretize_boundary(const Solid& solid, const PolylineOptions& options) {
  const std::vector<EdgeGroup> groups = edge_groups(solid);
  SolidBoundary out;
  out.polylines.resize(solid.patches().size());
  // Segment ends: node 2k is the start of segment use k, 2k + 1 its end.
  std::map<SegmentUse, int> use_index;
  for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
    const CsgTree2D& region = solid.patch(p).region;
    out.polylines[static_cast<std::size_t>(p)].resize(static_cast<std::size_t>(region.size()));
    for (int l = 0; l < region.size(); ++l) {
      out.polylines[static_cast<std::size_t>(p)][static_cast<std::size_t>(l)].resize(static_cast<std::size_t>(region.loop(l).size()));
      for (int s = 0; s < region.loop(l).size(); ++s) {
        const int k = static_cast<int>(use_index.size());
        use_index[SegmentUse{p, l, s}] = k;
      }
    }
  }
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    for (const SegmentUse& use : groups[static_cast<std::size_t>(g)].uses) out.group_of[use] = g;
  }

  std::vector<GroupPolyline> lines(groups.size());
  parallel_for_each(groups.size(), options.threads, [&](std::size_t g) {
    const auto level = options.refine_level.find(static_cast<int>(g));
    const int extra = level == options.refine_level.end() ? 0 : level->second;
    const double chord = options.chord_tolerance / std::pow(4.0, extra);
    const double angle = options.angle_tolerance / std::pow(2.0, extra);
    lines[g] = GroupDiscretizer(solid, groups[g], chord, angle).run();
  });

  VertexClasses classes;
  for (std::size_t i = 0; i < 2 * use_index.size(); ++i) classes.add();
  for (const auto& [use, k] : use_index) {
    const TrimLoop& loop = solid.patch(use.patch).region.loop(use.loop);
    const SegmentUse following{use.patch, use.loop, (use.segment + 1) % loop.size()};
    classes.unite(2 * k + 1, 2 * use_index.at(following));
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const EdgeGroup& group = groups[g];
    const int first = use_index.at(group.uses[0]);
    if (group.degenerate && lines[g].collapsed) classes.unite(2 * first, 2 * first + 1);
    for (std::size_t k = 1; k < group.uses.size(); ++k) {
      const int other = use_index.at(group.uses[k]);
      const bool reversed = lines[g].reversed[k];
      classes.unite(2 * first, 2 * other + (reversed ? 1 : 0));
      classes.unite(2 * first + 1, 2 * other + (reversed ? 0 : 1));
    }
  }

  // Mesh vertices: B-rep vertices first (in order of their first segment end), then the
  // polylines' interior points, group by group.
  std::map<int, int> vertex_of_class;
  auto vertex_at = [&](int node, const Vec3& where) {
    const int c = classes.find(node);
    const auto [it, inserted] = vertex_of_class.emplace(c, static_cast<int>(out.positions.size()));
    if (inserted) out.positions.push_back(where);
    return it->second;
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const EdgeGroup& group = groups[g];
    const GroupPolyline& line = lines[g];
    const int first = use_index.at(group.uses[0]);
    std::vector<int> ids(line.samples.size());
    ids.front() = vertex_at(2 * first, line.samples.front().point);
    ids.back() = vertex_at(2 * first + 1, line.samples.back().point);
    for (std::size_t i = 1; i + 1 < line.samples.size(); ++i) {
      if (group.degenerate && line.collapsed) {
        ids[i] = ids.front();
      } else {
        ids[i] = static_cast<int>(out.positions.size());
        out.positions.push_back(line.samples[i].point);
      }
    }
    for (std::size_t k = 0; k < group.uses.size(); ++k) {
      const SegmentUse& use = group.uses[k];
      SegmentPolyline& poly = out.polylines[static_cast<std::size_t>(use.patch)][static_cast<std::size_t>(use.loop)]
                                           [static_cast<std::size_t>(use.segment)];
      for (std::size_t i = 0; i < line.samples.size(); ++i) {
        poly.params.push_back(line.samples[i].params[k]);
        poly.vertices.push_back(ids[i]);
      }
      if (line.reversed[k]) {
        std::reverse(poly.params.begin(), poly.params.end());
        std::reverse(poly.vertices.begin(), poly.vertices.end());
      }
    }
  }
  return out;
}

}  // namespace brep::tess
