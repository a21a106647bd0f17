#include "ssi/edge_crossings.hpp"

#include <algorithm>
#include <tuple>

#include "geom/detail/de_casteljau.hpp"
#include "ssi/piece_tree.hpp"

namespace brep::ssi {

namespace {

using geom::Vec4;

// An iso-line at a smaller sine to the intersection curve touches it rather than crosses.
constexpr double kTouchingSine = 1e-4;

// A rational Bezier curve (homogeneous points) on [t0, t1] of the surface's free parameter.
struct CurvePiece {
  std::vector<Vec4> points;
  double t0 = 0.0, t1 = 1.0;
};

geom::Box3 curve_box(const CurvePiece& c) {
  geom::Box3 box;
  for (const Vec4& h : c.points) box.extend(geom::Vec3(h.head<3>() / h[3]));
  return box;
}

std::pair<CurvePiece, CurvePiece> split_curve(const CurvePiece& c) {
  const int n = static_cast<int>(c.points.size()) - 1;
  std::pair<CurvePiece, CurvePiece> out{c, c};
  geom::detail::de_casteljau_split(c.points.data(), 1, n, 0.5, out.first.points.data(), out.second.points.data());
  const double mid = 0.5 * (c.t0 + c.t1);
  out.first.t1 = mid;
  out.second.t0 = mid;
  return out;
}

// The iso-line of the patch at `value` along d as a Bezier curve in the other parameter.
CurvePiece iso_curve(const geom::BezierPatch& patch, geom::Direction d, double value) {
  const int p = patch.degree_u(), q = patch.degree_v();
  CurvePiece c;
  if (d == geom::Direction::kU) {
    const double s = (value - patch.u0()) / (patch.u1() - patch.u0());
    for (int j = 0; j <= q; ++j) {
      c.points.push_back(geom::detail::de_casteljau_point(&patch.homogeneous_points()[static_cast<std::size_t>(j)],
                                                          q + 1, p, s));
    }
    c.t0 = patch.v0();
    c.t1 = patch.v1();
  } else {
    const double s = (value - patch.v0()) / (patch.v1() - patch.v0());
    for (int i = 0; i <= p; ++i) {
      c.points.push_back(geom::detail::de_casteljau_point(
          &patch.homogeneous_points()[static_cast<std::size_t>(i * (q + 1))], 1, q, s));
    }
    c.t0 = patch.u0();
    c.t1 = patch.u1();
  }
  return c;
}

struct Search {
  const SurfacePair& surfaces;
  bool on_a;
  geom::Direction d;
  double value;
  double stop_size;
  geom::Box2 other_rect;  // parameters of the other piece, slightly grown
  double curve_slack;
  double curve_t0, curve_t1;
  std::vector<State>& out;

  // State layout: the curve's surface takes slots 0-1 (A) or 2-3 (B).
  State start(double t, double ou, double ov) const {
    const int base = on_a ? 0 : 2, other = on_a ? 2 : 0;
    State x;
    x[base + (d == geom::Direction::kU ? 0 : 1)] = value;
    x[base + (d == geom::Direction::kU ? 1 : 0)] = t;
    x[other] = ou;
    x[other + 1] = ov;
    return x;
  }

  void newton(double t, double ou, double ov) {
    const int fixed = (on_a ? 0 : 2) + (d == geom::Direction::kU ? 0 : 1);
    Constraint c;
    c.kind = Constraint::Kind::kParameter;
    c.index = fixed;
    c.value = value;
    const std::optional<State> x = surfaces.correct(start(t, ou, ov), c);
    if (!x) return;
    const int free_slot = (on_a ? 0 : 2) + (d == geom::Direction::kU ? 1 : 0);
    const int other = on_a ? 2 : 0;
    if ((*x)[free_slot] < curve_t0 - curve_slack || (*x)[free_slot] > curve_t1 + curve_slack) return;
    if (!other_rect.contains(geom::Vec2((*x)[other], (*x)[other + 1]))) return;
    if (touches(*x)) return;
    out.push_back(*x);
  }

  // The intersection curve only touches the iso-line there (a circle inscribed in a plane's
  // rectangle): Newton is singular, and its point a square root of the tolerance off along
  // the curve. No start: the curve does not cross the edge, and is found from elsewhere.
  // (Where the normals are parallel the surfaces touch: a contact, kept.)
  bool touches(const State& x) const {
    const PairFrame f = surfaces.frame(x);
    if (f.sine < kTouchingSine) return false;
    const geom::SurfaceD2& s = on_a ? f.a : f.b;
    const geom::Vec3 along = d == geom::Direction::kU ? s.dv : s.du;
    return along.norm() > 0.0 && f.tangent.cross(along).norm() < kTouchingSine * along.norm();
  }

  void run(const CurvePiece& c, const geom::BezierPatch& q, int depth) {
    surfaces.options().budget.check("ssi: crossing piece boundaries");
    const geom::Box3 bc = curve_box(c), bq = q.control_box();
    if (!bc.overlaps(bq, surfaces.point_tolerance())) return;
    const double sc = bc.diagonal(), sq = bq.diagonal();
    if (std::max(sc, sq) <= stop_size || depth >= 60) {
      newton(0.5 * (c.t0 + c.t1), 0.5 * (q.u0() + q.u1()), 0.5 * (q.v0() + q.v1()));
      return;
    }
    if (sc >= sq) {
      auto [c1, c2] = split_curve(c);
      run(c1, q, depth + 1);
      run(c2, q, depth + 1);
      return;
    }
    const geom::Direction dq = extent(q, geom::Direction::kU) >= extent(q, geom::Direction::kV) ? geom::Direction::kU
                                                                                                 : geom::Direction::kV;
    const double mid = dq == geom::Direction::kU ? 0.5 * (q.u0() + q.u1()) : 0.5 * (q.v0() + q.v1());
    auto [q1, q2] = q.split(dq, mid);
    run(c, q1, depth + 1);
    run(c, q2, depth + 1);
  }
};

// Newton starts once both boxes are this fraction of the larger starting box: small enough
// that a transversal crossing is in Newton's basin, and a handful of starts per crossing.
constexpr double kNewtonStartFraction = 1.0 / 16.0;
// Crossings a little outside the rectangles still count (the neighbouring pair would find
// them too; duplicates are merged later).
constexpr double kRectangleSlack = 1e-9;

}  // namespace

void iso_line_crossings(const SurfacePair& surfaces, const geom::BezierPatch& on, bool on_a, geom::Direction d,
                        double value, const geom::BezierPatch& other, std::vector<State>& out) {
  const CurvePiece c = iso_curve(on, d, value);
  const double start = std::max(curve_box(c).diagonal(), other.control_box().diagonal());
  geom::Box2 rect;
  const double su = kRectangleSlack * (other.u1() - other.u0()), sv = kRectangleSlack * (other.v1() - other.v0());
  rect.extend(geom::Vec2(other.u0() - su, other.v0() - sv));
  rect.extend(geom::Vec2(other.u1() + su, other.v1() + sv));
  Search search{surfaces, on_a, d, value, std::max(kNewtonStartFraction * start, 1e2 * surfaces.point_tolerance()),
                rect, kRectangleSlack * (c.t1 - c.t0), c.t0, c.t1, out};
  search.run(c, other, 0);
}

void pair_edge_crossings(const SurfacePair& surfaces, const geom::BezierPatch& pa, const geom::BezierPatch& pb,
                         std::vector<State>& out) {
  for (const auto& [on, on_a, other] : {std::tuple{&pa, true, &pb}, std::tuple{&pb, false, &pa}}) {
    iso_line_crossings(surfaces, *on, on_a, geom::Direction::kU, on->u0(), *other, out);
    iso_line_crossings(surfaces, *on, on_a, geom::Direction::kU, on->u1(), *other, out);
    iso_line_crossings(surfaces, *on, on_a, geom::Direction::kV, on->v0(), *other, out);
    iso_line_crossings(surfaces, *on, on_a, geom::Direction::kV, on->v1(), *other, out);
  }
}

}  // namespace brep::ssi
