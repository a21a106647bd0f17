#include "boolean/face_merging.hpp"

#include <cmath>
#include <numeric>
#include <optional>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "geom/bounds.hpp"
#include "geom/reparametrization.hpp"

namespace brep::boolean {

namespace {

using geom::Vec2;
using geom::Vec3;

// Twins' parallelogram defect, as a fraction of the tolerance, below which a bilinear patch
// is a plane in its parameters (primitives and imported planes are exact parallelograms).
constexpr double kAffinity = 1e-3;
// How far the merged face's area may be off the sum of its faces' (relative): the merge is
// exact, so only quadrature rounding.
constexpr double kAreaAgreement = 1e-9;

// X(u, v) = origin + u du + v dv.
struct AffinePlane {
  Vec3 origin, du, dv;
  Vec3 at(double u, double v) const { return origin + u * du + v * dv; }
  Vec3 unit_normal() const { return du.cross(dv).normalized(); }
};

std::optional<AffinePlane> affine_plane(const geom::NurbsSurface& s, double tol) {
  if (s.degree_u() != 1 || s.degree_v() != 1 || s.count_u() != 2 || s.count_v() != 2) return std::nullopt;
  if (s.is_rational()) {
    for (const geom::Vec4& h : s.homogeneous_points()) {
      if (std::abs(h[3] - s.homogeneous_point(0, 0)[3]) > 1e-15 * h[3]) return std::nullopt;
    }
  }
  const Vec3 p00 = s.control_point(0, 0), p01 = s.control_point(0, 1), p10 = s.control_point(1, 0),
             p11 = s.control_point(1, 1);
  if ((p11 - p10 - p01 + p00).norm() > kAffinity * tol) return std::nullopt;
  AffinePlane a;
  a.du = (p10 - p00) / (s.last_u() - s.first_u());
  a.dv = (p01 - p00) / (s.last_v() - s.first_v());
  if (!(a.du.cross(a.dv).norm() > 0.0)) return std::nullopt;
  a.origin = p00 - s.first_u() * a.du - s.first_v() * a.dv;
  return a;
}

// The affine map from the parameters of `from` to those of `to` (both one plane): x -> m x + c.
struct AffineMap2 {
  Eigen::Matrix2d m;
  Vec2 c;
};

AffineMap2 map_between(const AffinePlane& from, const AffinePlane& to) {
  Eigen::Matrix2d gram;
  gram << to.du.dot(to.du), to.du.dot(to.dv), to.du.dot(to.dv), to.dv.dot(to.dv);
  const Eigen::Matrix2d inverse = gram.inverse();
  const auto coordinates = [&](const Vec3& d) { return Vec2(inverse * Vec2(to.du.dot(d), to.dv.dot(d))); };
  AffineMap2 out;
  out.m.col(0) = coordinates(from.du);
  out.m.col(1) = coordinates(from.dv);
  out.c = coordinates(from.origin - to.origin);
  return out;
}

geom::NurbsCurve2 mapped(const geom::NurbsCurve2& c, const AffineMap2& map) {
  std::vector<geom::Vec3> points = c.homogeneous_points();
  for (geom::Vec3& h : points) {
    const Vec2 x = map.m * Vec2(h.x(), h.y()) + map.c * h.z();
    h.x() = x.x(), h.y() = x.y();
  }
  return geom::NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(points));
}

struct Planar {
  AffinePlane plane;
  Vec3 outward;
};

bool coplanar(const Planar& a, const TrimmedPatch& q, const Planar& b, double tol) {
  if (a.outward.dot(b.outward) <= 0.0) return false;
  const geom::NurbsSurface& s = q.surface;
  for (const double u : {s.first_u(), s.last_u()}) {
    for (const double v : {s.first_v(), s.last_v()}) {
      if (std::abs((b.plane.at(u, v) - a.plane.origin).dot(a.outward)) > tol) return false;
    }
  }
  return true;
}

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  }
  return i;
}

struct Piece {
  geom::NurbsCurve2 curve;
  Vec2 start, end;
  bool used = false;
};

// The pieces chained into loops, each next piece starting where the last ended; nullopt when
// a loop's end has more than one piece to go on with, or none.
std::optional<std::vector<TrimLoop>> chain(std::vector<Piece> pieces, double ptol) {
  std::vector<TrimLoop> loops;
  const auto starting_at = [&](const Vec2& x) {
    std::vector<std::size_t> found;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (!pieces[k].used && (pieces[k].start - x).norm() <= ptol) found.push_back(k);
    }
    return found;
  };
  for (std::size_t first = 0; first < pieces.size(); ++first) {
    if (pieces[first].used) continue;
    pieces[first].used = true;
    std::vector<TrimSegment> segments{{pieces[first].curve, EdgeId{}}};
    Vec2 end = pieces[first].end;
    for (std::size_t guard = 0;; ++guard) {
      if (guard > pieces.size()) return std::nullopt;
      const std::vector<std::size_t> next = starting_at(end);
      const bool closed = (end - pieces[first].start).norm() <= ptol;
      if (closed && next.empty()) break;
      if (next.size() != 1 || closed) return std::nullopt;
      Piece& p = pieces[next.front()];
      p.used = true;
      segments.push_back({p.curve, EdgeId{}});
      end = p.end;
    }
    loops.emplace_back(std::move(segments));
  }
  return loops;
}

// The patches of `group` (indices into the solid's) as one patch on the plane of the first,
// or nullopt (see merge_coplanar_faces).
std::optional<TrimmedPatch> merged_patch(const Solid& solid, const std::vector<int>& group,
                                         const std::vector<std::optional<Planar>>& planar,
                                         const std::vector<bool>& inner_edge, double link_tol) {
  const TrimmedPatch& first = solid.patch(group.front());
  const AffinePlane& to = planar[static_cast<std::size_t>(group.front())]->plane;
  std::vector<Piece> pieces;
  geom::Box2 box;
  double area = 0.0;
  for (const int p : group) {
    const TrimmedPatch& patch = solid.patch(p);
    area += patch_area(patch);
    const AffineMap2 map = map_between(planar[static_cast<std::size_t>(p)]->plane, to);
    const bool flip = map.m.determinant() < 0.0;  // the loops' handedness turns over
    for (int l = 0; l < patch.region.size(); ++l) {
      for (const TrimSegment& seg : patch.region.loop(l).segments()) {
        if (seg.edge.valid() && inner_edge[static_cast<std::size_t>(seg.edge.index)]) continue;
        geom::NurbsCurve2 c = mapped(seg.curve, map);
        if (flip) c = geom::reversed(c);
        box.extend(geom::control_box(c));
        pieces.push_back({c, c.evaluate(c.first_param()), c.evaluate(c.last_param())});
      }
    }
  }
  if (box.is_empty() || !(box.max.x() > box.min.x()) || !(box.max.y() > box.min.y())) return std::nullopt;
  const double u0 = box.min.x(), u1 = box.max.x(), v0 = box.min.y(), v1 = box.max.y();
  geom::NurbsSurface surface(1, 1, {u0, u0, u1, u1}, {v0, v0, v1, v1}, 2, 2,
                             {to.at(u0, v0), to.at(u0, v1), to.at(u1, v0), to.at(u1, v1)});
  const double ptol = parametric_tolerance(surface, link_tol);
  std::optional<std::vector<TrimLoop>> loops = chain(std::move(pieces), ptol);
  if (!loops) return std::nullopt;
  TrimmedPatch out{std::move(surface), CsgTree2D{}, first.reversed};
  try {
    out.region = CsgTree2D::from_handedness(std::move(*loops), ptol);
  } catch (const Error&) {
    return std::nullopt;
  }
  if (std::abs(patch_area(out) - area) > kAreaAgreement * area) return std::nullopt;
  return out;
}

}  // namespace

Solid merge_coplanar_faces(const Solid& solid, double tol, double link_tol) {
  const std::size_t n = solid.patches().size();
  std::vector<std::optional<Planar>> planar(n);
  for (std::size_t p = 0; p < n; ++p) {
    const TrimmedPatch& patch = solid.patches()[p];
    if (const std::optional<AffinePlane> a = affine_plane(patch.surface, tol)) {
      planar[p] = Planar{*a, a->unit_normal() * patch.orientation_sign()};
    }
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> inner_edge(solid.edges().size(), false);
  bool any = false;
  for (std::size_t e = 0; e < solid.edges().size(); ++e) {
    const Edge& edge = solid.edges()[e];
    if (edge.uses.size() != 2) continue;
    const int p = edge.uses[0].patch, q = edge.uses[1].patch;
    if (p == q || !planar[static_cast<std::size_t>(p)] || !planar[static_cast<std::size_t>(q)]) continue;
    if (!coplanar(*planar[static_cast<std::size_t>(p)], solid.patch(q), *planar[static_cast<std::size_t>(q)], tol)) {
      continue;
    }
    inner_edge[e] = true;
    parent[static_cast<std::size_t>(root(parent, p))] = root(parent, q);
    any = true;
  }
  if (!any) return solid;
  std::vector<std::vector<int>> groups(n);
  for (std::size_t p = 0; p < n; ++p) groups[static_cast<std::size_t>(root(parent, static_cast<int>(p)))].push_back(static_cast<int>(p));
  std::vector<TrimmedPatch> patches;
  bool merged_any = false;
  for (std::size_t p = 0; p < n; ++p) {
    const std::vector<int>& group = groups[static_cast<std::size_t>(root(parent, static_cast<int>(p)))];
    if (group.size() == 1) {
      patches.push_back(solid.patches()[p]);
      continue;
    }
    if (group.front() != static_cast<int>(p)) continue;  // merged with its group's first, or kept below
    if (std::optional<TrimmedPatch> m = merged_patch(solid, group, planar, inner_edge, link_tol)) {
      patches.push_back(std::move(*m));
      merged_any = true;
    } else {
      for (const int q : group) patches.push_back(solid.patch(q));
    }
  }
  if (!merged_any) return solid;
  return link_by_geometry(std::move(patches), link_tol);
}

}  // namespace brep::boolean
