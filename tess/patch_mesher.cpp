#include "tess/patch_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "geom/segment_distance.hpp"
#include "tess/domain_triangulation.hpp"

namespace brep::tess {

namespace {

using geom::distance_to_segment;
using geom::Vec2;
using geom::Vec3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct SurfacePoint {
  Vec3 point;
  Vec3 normal;
  bool singular = false;  // Su x Sv vanishes: the normal is a limit (a pole, an apex, a collapsed corner)
};

SurfacePoint sample(const geom::NurbsSurface& s, const Vec2& uv) {
  const geom::SurfaceD1 d = s.evaluate_d1(uv.x(), uv.y());
  Vec3 n = d.du.cross(d.dv);
  const double len = n.norm();
  // At a pole the cross product vanishes: the limit normal instead.
  const double scale = std::max(d.du.norm(), d.dv.norm());
  if (len > 1e-8 * scale * scale && len > 0.0) return {d.point, n / len, false};
  return {d.point, s.normal(uv.x(), uv.y()), true};
}

// The domain is triangulated in (u su, v sv), with su and sv the surface's mean speeds, so that
// Delaunay's round triangles are round on the surface too, whatever the parametrisation.
struct DomainScale {
  double su = 1.0, sv = 1.0;
  Vec2 to_plane(const Vec2& uv) const { return {uv.x() * su, uv.y() * sv}; }
};

DomainScale scale_of(const geom::NurbsSurface& s, const geom::Box2& box) {
  double su = 0.0, sv = 0.0;
  constexpr int kSamples = 5;
  for (int i = 0; i < kSamples; ++i) {
    for (int j = 0; j < kSamples; ++j) {
      const double u = box.min.x() + (box.max.x() - box.min.x()) * (i + 0.5) / kSamples;
      const double v = box.min.y() + (box.max.y() - box.min.y()) * (j + 0.5) / kSamples;
      const geom::SurfaceD1 d = s.evaluate_d1(u, v);
      su += d.du.norm();
      sv += d.dv.norm();
    }
  }
  if (!(su > 0.0) && !(sv > 0.0)) return {};
  if (!(su > 0.0)) su = sv;
  if (!(sv > 0.0)) sv = su;
  return {su / (kSamples * kSamples), sv / (kSamples * kSamples)};
}

// Breaks of a knot vector inside [lo, hi], with lo and hi.
std::vector<double> spans_in(const std::vector<double>& knots, double lo, double hi) {
  std::vector<double> out{lo};
  for (double k : knots) {
    if (k > out.back() && k < hi) out.push_back(k);
  }
  out.push_back(hi);
  return out;
}

// The parameter steps in u and v that keep a flat triangle within the chord tolerance (by the
// second fundamental form: sag = h^2 |L| / 8) and the normal within the angle tolerance.
std::array<double, 2> required_steps(const geom::NurbsSurface& s, double u, double v, double chord, double angle) {
  geom::Vec3 d[4][4];
  s.derivatives(u, v, 2, d);
  const Vec3& su = d[1][0];
  const Vec3& sv = d[0][1];
  const Vec3 n_raw = su.cross(sv);
  const double len = n_raw.norm();
  if (!(len > 1e-10 * su.norm() * sv.norm()) || !(len > 0.0)) return {kInfinity, kInfinity};
  const Vec3 n = n_raw / len;
  const Vec3 nu_raw = d[2][0].cross(sv) + su.cross(d[1][1]);
  const Vec3 nv_raw = d[1][1].cross(sv) + su.cross(d[0][2]);
  const double turn_u = (nu_raw - n * n.dot(nu_raw)).norm() / len;
  const double turn_v = (nv_raw - n * n.dot(nv_raw)).norm() / len;
  // The angle's step is never below a tenth of the chord tolerance in space (as in the
  // refinement): near a singular row the normal turns arbitrarily fast.
  auto step = [&](double normal_curvature, double turn, double speed) {
    double h = kInfinity;
    if (std::abs(normal_curvature) > 0.0) h = std::sqrt(8.0 * chord / std::abs(normal_curvature));
    if (turn > 0.0) h = std::min(h, std::max(angle / turn, 0.1 * chord / speed));
    return h;
  };
  return {step(d[2][0].dot(n), turn_u, su.norm()), step(d[0][2].dot(n), turn_v, sv.norm())};
}

// Rows of points over the region's box: rows in v as close as the v curvature asks, and along
// each row points as close as the u curvature of that stretch asks.
struct GridPoint {
  Vec2 uv;
  double spacing;  // the smaller local step, in the scaled plane
};

std::vector<GridPoint> grid_points(const geom::NurbsSurface& s, const geom::Box2& box, const DomainScale& scale,
                                   const PatchMeshOptions& options) {
  const std::vector<double> us = spans_in(s.knots_u(), box.min.x(), box.max.x());
  const std::vector<double> vs = spans_in(s.knots_v(), box.min.y(), box.max.y());
  const std::size_t nu = us.size() - 1, nv = vs.size() - 1;
  std::vector<double> hu(nu * nv, kInfinity), hv(nu * nv, kInfinity);
  constexpr int kSamples = 3;
  for (std::size_t i = 0; i < nu; ++i) {
    for (std::size_t j = 0; j < nv; ++j) {
      for (int a = 0; a < kSamples; ++a) {
        for (int b = 0; b < kSamples; ++b) {
          const double u = us[i] + (us[i + 1] - us[i]) * (a + 0.5) / kSamples;
          const double v = vs[j] + (vs[j + 1] - vs[j]) * (b + 0.5) / kSamples;
          const auto h = required_steps(s, u, v, options.chord_tolerance, options.angle_tolerance);
          hu[i * nv + j] = std::min(hu[i * nv + j], h[0]);
          hv[i * nv + j] = std::min(hv[i * nv + j], h[1]);
        }
      }
    }
  }
  // Counts per span, capped so that a face stays within the vertex budget.
  // No curvature across a direction (a plane, a cylinder along its axis): no rows there, the
  // trims' points span it.
  auto count = [](double length, double h) {
    if (!(h < kInfinity)) return 0.0;
    return std::max(1.0, std::ceil(length / h));
  };
  double estimate = 0.0;
  std::vector<double> rows(nv, 1.0);
  for (std::size_t j = 0; j < nv; ++j) {
    double h = kInfinity;
    for (std::size_t i = 0; i < nu; ++i) h = std::min(h, hv[i * nv + j]);
    rows[j] = count(vs[j + 1] - vs[j], h);
    double per_row = 0.0;
    for (std::size_t i = 0; i < nu; ++i) per_row += count(us[i + 1] - us[i], hu[i * nv + j]);
    estimate += rows[j] * per_row;
  }
  const double budget = 0.5 * options.max_vertices;
  const double thin = estimate > budget ? std::sqrt(budget / estimate) : 1.0;
  std::vector<GridPoint> out;
  for (std::size_t j = 0; j < nv; ++j) {
    if (rows[j] == 0.0) continue;
    const double n_rows = std::max(1.0, std::floor(rows[j] * thin));
    const double dv = (vs[j + 1] - vs[j]) / n_rows;
    for (int r = 0; r < static_cast<int>(n_rows); ++r) {
      // Cell centres: never on the box's edges, which are trims as often as not.
      const double v = vs[j] + (r + 0.5) * dv;
      std::vector<GridPoint> row;
      for (std::size_t i = 0; i < nu; ++i) {
        const double wanted = count(us[i + 1] - us[i], hu[i * nv + j]);
        if (wanted == 0.0) continue;
        const double n_points = std::max(1.0, std::floor(wanted * thin));
        const double du = (us[i + 1] - us[i]) / n_points;
        for (int k = 0; k < static_cast<int>(n_points); ++k) {
          row.push_back({Vec2(us[i] + (k + 0.5) * du, v), std::min(du * scale.su, dv * scale.sv)});
        }
      }
      // Serpentine order keeps each insertion's walk short.
      if (r % 2 == 1) std::reverse(row.begin(), row.end());
      out.insert(out.end(), row.begin(), row.end());
    }
  }
  return out;
}

class PatchMesher {
 public:
  PatchMesher(const TrimmedPatch& patch, const std::vector<std::vector<BoundaryPoint>>& loops,
              const std::vector<Vec3>& positions, const PatchMeshOptions& options)
      : surface_(patch.surface), loops_(loops), positions_(positions), options_(options),
        box_(domain_box(loops)), scale_(scale_of(surface_, box_)),
        triangulation_(scaled_box()) {
    vertices_.resize(3);  // the triangulation's frame
  }

  PatchMeshResult run() {
    PatchMeshResult result;
    if (!insert_boundary(result)) return result;
    if (!triangulation_.mark_inside()) {
      result.error = "its trim loops cross or do not bound a region in the parameter domain";
      return result;
    }
    insert_grid();
    result.mesh.emplace();
    refine(*result.mesh);
    collect(*result.mesh);
    return result;
  }

 private:
  geom::Box2 domain_box(const std::vector<std::vector<BoundaryPoint>>& loops) const {
    geom::Box2 box;
    for (const auto& loop : loops) {
      for (const BoundaryPoint& p : loop) box.extend(snapped(p.uv));
    }
    return box;
  }
  geom::Box2 scaled_box() const {
    geom::Box2 b;
    if (!box_.is_empty()) {
      b.extend(scale_.to_plane(box_.min));
      b.extend(scale_.to_plane(box_.max));
    }
    return b;
  }

  int add_vertex(int v, int shared, const Vec2& uv, const SurfacePoint& at) {
    if (v >= static_cast<int>(vertices_.size())) vertices_.resize(static_cast<std::size_t>(v) + 1);
    if (v >= static_cast<int>(pole_axis_.size())) pole_axis_.resize(static_cast<std::size_t>(v) + 1, -1);
    if (v >= static_cast<int>(singular_.size())) singular_.resize(static_cast<std::size_t>(v) + 1, 0);
    singular_[static_cast<std::size_t>(v)] = at.singular;
    vertices_[static_cast<std::size_t>(v)] = {shared, uv, shared >= 0 ? positions_[static_cast<std::size_t>(shared)] : at.point,
                                              at.normal};
    return v;
  }

  // Trim points meant to lie on the domain's edges (seams, degenerate edges) are put exactly
  // there: a rounding error off a straight row of trim points would give ear triangles of
  // three trim points, flat fins standing across the surface.
  Vec2 snapped(Vec2 uv) const {
    const double eps_u = 1e-12 * (surface_.last_u() - surface_.first_u());
    const double eps_v = 1e-12 * (surface_.last_v() - surface_.first_v());
    for (double edge : {surface_.first_u(), surface_.last_u()}) {
      if (std::abs(uv.x() - edge) <= eps_u) uv.x() = edge;
    }
    for (double edge : {surface_.first_v(), surface_.last_v()}) {
      if (std::abs(uv.y() - edge) <= eps_v) uv.y() = edge;
    }
    return uv;
  }

  bool insert_boundary(PatchMeshResult& result) {
    std::vector<std::vector<int>> local(loops_.size());
    // The polygon point each triangulation vertex came from, for reporting crossings.
    std::vector<std::array<int, 2>> origin;
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      for (std::size_t k = 0; k < loops_[l].size(); ++k) {
        const BoundaryPoint p{snapped(loops_[l][k].uv), loops_[l][k].vertex};
        const int before = triangulation_.vertex_count();
        const int v = triangulation_.insert(scale_.to_plane(p.uv), triangulation_.last_triangle());
        if (v < 0) {
          result.error = "a trim point lies outside its domain";
          return false;
        }
        if (v >= before) {
          add_vertex(v, p.vertex, p.uv, sample(surface_, p.uv));
          // A point of a degenerate edge: its neighbour on the loop is the same vertex.
          const std::size_t n = loops_[l].size();
          for (const std::size_t other : {(k + 1) % n, (k + n - 1) % n}) {
            if (other == k || loops_[l][other].vertex != p.vertex || p.vertex < 0) continue;
            const Vec2 d = snapped(loops_[l][other].uv) - p.uv;
            if (d.squaredNorm() > 0.0) pole_axis_[static_cast<std::size_t>(v)] = std::abs(d.x()) >= std::abs(d.y()) ? 0 : 1;
          }
          origin.resize(static_cast<std::size_t>(v) + 1, {-1, -1});
          origin[static_cast<std::size_t>(v)] = {static_cast<int>(l), static_cast<int>(k)};
        }
        local[l].push_back(v);
      }
    }
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      const std::size_t n = local[l].size();
      for (std::size_t k = 0; k < n; ++k) {
        const int a = local[l][k], b = local[l][(k + 1) % n];
        const auto status = triangulation_.constrain(a, b);
        if (status == DomainTriangulation::ConstraintStatus::kOk) continue;
        result.conflicts.push_back({static_cast<int>(l), static_cast<int>(k)});
        result.conflicts.push_back({static_cast<int>(l), static_cast<int>((k + 1) % n)});
        if (status == DomainTriangulation::ConstraintStatus::kCrossesConstraint) {
          for (int v : triangulation_.crossed_constraint()) {
            if (v >= 0 && v < static_cast<int>(origin.size()) && origin[static_cast<std::size_t>(v)][0] >= 0) {
              result.conflicts.push_back(origin[static_cast<std::size_t>(v)]);
            }
          }
        }
      }
    }
    if (!result.conflicts.empty()) {
      result.error = "trim segments cross in the parameter domain";
      return false;
    }
    return true;
  }

  bool has_pole_corner(int t) const {
    for (int v : triangulation_.triangle(t).v) {
      if (pole_axis_[static_cast<std::size_t>(v)] >= 0) return true;
    }
    return false;
  }

  double longest_side(int t) const {
    const auto& tri = triangulation_.triangle(t);
    double longest = 0.0;
    for (int i = 0; i < 3; ++i) {
      longest = std::max(longest, (triangulation_.point(tri.v[static_cast<std::size_t>(i)]) -
                                   triangulation_.point(tri.v[static_cast<std::size_t>((i + 1) % 3)])).norm());
    }
    return longest;
  }

  // Whether q keeps clear of the triangle's vertices and constraint edges.
  bool clear_of_boundary(const DomainTriangulation::Triangle& tri, const Vec2& q, double radius) const {
    for (int i = 0; i < 3; ++i) {
      const Vec2& a = triangulation_.point(tri.v[static_cast<std::size_t>(i)]);
      if ((a - q).norm() < radius) return false;
      if (!tri.fixed[static_cast<std::size_t>(i)]) continue;
      const Vec2& b = triangulation_.point(tri.v[static_cast<std::size_t>((i + 1) % 3)]);
      const Vec2& c = triangulation_.point(tri.v[static_cast<std::size_t>((i + 2) % 3)]);
      if (distance_to_segment(q, b, c) < radius) return false;
    }
    return true;
  }

  // Where the surface degenerates (a singular iso-line inside the domain) distinct parameters
  // give one point: a second vertex there would make a fan of zero-area triangles around it.
  bool on_a_vertex(const DomainTriangulation::Triangle& tri, const Vec3& p) const {
    for (int v : tri.v) {
      if ((vertices_[static_cast<std::size_t>(v)].point - p).norm() <= 1e-7 * options_.chord_tolerance) return true;
    }
    return false;
  }

  void insert_grid() {
    int hint = triangulation_.last_triangle();
    for (const GridPoint& g : grid_points(surface_, box_, scale_, options_)) {
      const Vec2 q = scale_.to_plane(g.uv);
      const auto where = triangulation_.locate(q, hint);
      if (where.triangle < 0) continue;
      hint = where.triangle;
      const auto& tri = triangulation_.triangle(where.triangle);
      if (!tri.inside || where.vertex >= 0) continue;
      // Points too near the trims would make slivers against them.
      if (!clear_of_boundary(tri, q, 0.3 * g.spacing)) continue;
      const SurfacePoint at = sample(surface_, g.uv);
      if (on_a_vertex(tri, at.point)) continue;
      const int v = triangulation_.insert_at(q, where);
      if (v < 0) continue;
      add_vertex(v, -1, g.uv, at);
      hint = triangulation_.last_triangle();
    }
  }

  struct Refinement {
    Vec2 uv;
    SurfacePoint at;
    Vec2 centroid;  // the second choice, when uv cannot take a point
  };

  // Where to insert a point so that triangle t gets closer to the surface, or nothing when it
  // is within both tolerances (or cannot be improved: degenerate in 3D, too small).
  std::optional<Refinement> needed(int t) const {
    const auto& tri = triangulation_.triangle(t);
    const PatchMesh::Vertex* v[3];
    for (int i = 0; i < 3; ++i) v[i] = &vertices_[static_cast<std::size_t>(tri.v[static_cast<std::size_t>(i)])];
    for (int i = 0; i < 3; ++i) {
      if (v[i]->shared >= 0 && v[i]->shared == v[(i + 1) % 3]->shared) return std::nullopt;  // at a pole
    }
    Vec3 normal = (v[1]->point - v[0]->point).cross(v[2]->point - v[0]->point);
    const double len = normal.norm();
    if (!(len > 0.0)) return std::nullopt;
    normal /= len;
    const Vec2 a = triangulation_.point(tri.v[0]), b = triangulation_.point(tri.v[1]), c = triangulation_.point(tri.v[2]);
    const double domain_area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    if (!(domain_area > min_domain_area_)) return std::nullopt;

    // Deviation at the centroid and at the free sides' midpoints (trim sides are the
    // polylines', already within the tolerance).
    double worst_deviation = options_.chord_tolerance;
    int worst_side = -2;  // -1: the centroid
    SurfacePoint worst_at{};
    auto consider = [&](int side, const Vec2& uv, const Vec3& on_mesh) {
      const SurfacePoint s = sample(surface_, uv);
      const double deviation = std::abs((s.point - on_mesh).dot(s.normal));
      if (deviation > worst_deviation) {
        worst_deviation = deviation;
        worst_side = side;
        worst_at = s;
      }
    };
    // A pole corner's parameters, read level with `toward`.
    auto level = [&](int i, const Vec2& toward) -> Vec2 {
      Vec2 uv = v[i]->uv;
      const int axis = pole_axis_[static_cast<std::size_t>(tri.v[static_cast<std::size_t>(i)])];
      if (axis >= 0) uv[axis] = toward[axis];
      return uv;
    };
    auto side_middle = [&](int side) -> Vec2 {
      const int p = (side + 1) % 3, q = (side + 2) % 3;
      return 0.5 * (level(p, v[q]->uv) + level(q, v[p]->uv));
    };
    Vec2 corner_uv[3];
    for (int i = 0; i < 3; ++i) corner_uv[i] = level(i, 0.5 * (v[(i + 1) % 3]->uv + v[(i + 2) % 3]->uv));
    const Vec2 centroid = (corner_uv[0] + corner_uv[1] + corner_uv[2]) / 3.0;
    consider(-1, centroid, (v[0]->point + v[1]->point + v[2]->point) / 3.0);
    for (int i = 0; i < 3; ++i) {
      if (tri.fixed[static_cast<std::size_t>(i)]) continue;
      consider(i, side_middle(i), 0.5 * (v[(i + 1) % 3]->point + v[(i + 2) % 3]->point));
    }
    if (worst_side >= 0) return Refinement{side_middle(worst_side), worst_at, centroid};
    if (worst_side == -2) {
      // The angle test is on the exact normals at the corners, which every triangle has (a
      // sliver's own normal is noise); bisection brings them together.
      bool too_turned = false;
      // (Corners joined by a trim side are the polyline's business, and cannot be parted here.)
      // Nor is the normal at a singular point, a limit that may depend on the way in. And
      // below a tenth of the chord tolerance (OCCT's minimum size too) the angle no longer
      // asks for points: what still turns that fast is a crease or a near-singularity (a
      // collapsed edge), not something a mesh can follow.
      auto singular = [&](int i) {
        const auto k = static_cast<std::size_t>(tri.v[static_cast<std::size_t>(i)]);
        return pole_axis_[k] >= 0 || singular_[k];
      };
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (tri.fixed[static_cast<std::size_t>((i + 2) % 3)] || singular(i) || singular(j)) continue;
        if ((v[i]->point - v[j]->point).norm() < 0.1 * options_.chord_tolerance) continue;
        too_turned = too_turned || v[i]->normal.dot(v[j]->normal) < cos_angle_;
      }
      if (!too_turned) {
        // A triangle facing against its corners' normals is folded over: split it too, unless
        // it is a sliver (along a trim, say) whose fold lies within its height of its checked
        // longest side, or below the size floor.
        double longest = 0.0;
        for (int i = 0; i < 3; ++i) longest = std::max(longest, (v[(i + 1) % 3]->point - v[i]->point).norm());
        const double height = len / longest;
        bool folded = false;
        for (int i = 0; i < 3; ++i) folded = folded || (!singular(i) && normal.dot(v[i]->normal) < 0.0);
        if (!folded || height < 0.1 * options_.chord_tolerance) return std::nullopt;
      }
    }
    // Split the longest side when it is free (longest-edge bisection keeps triangles round,
    // where points at centroids would breed slivers), else insert the centroid.
    int longest_side = -1;
    double longest_length = 0.0, longest_free = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double l = (triangulation_.point(tri.v[static_cast<std::size_t>((i + 1) % 3)]) -
                        triangulation_.point(tri.v[static_cast<std::size_t>((i + 2) % 3)])).norm();
      longest_length = std::max(longest_length, l);
      if (!tri.fixed[static_cast<std::size_t>(i)] && l > longest_free) {
        longest_free = l;
        longest_side = i;
      }
    }
    if (longest_side >= 0 && longest_free >= 0.5 * longest_length) {
      const Vec2 uv = side_middle(longest_side);
      return Refinement{uv, sample(surface_, uv), centroid};
    }
    return Refinement{centroid, worst_side == -1 ? worst_at : sample(surface_, centroid), centroid};
  }

  // Inserts the point for refining triangle t, unless it falls on a vertex, outside, or hard
  // against a trim (where it would only make slivers along it, and slivers ask for more
  // points there: refinement would crawl into the trim). Not checked at a pole, where the
  // domain sides of a fan triangle say nothing of its size.
  bool insert_refinement(int t, const Vec2& uv, const SurfacePoint& at) {
    const Vec2 q = scale_.to_plane(uv);
    const auto where = triangulation_.locate(q, t);
    if (where.triangle < 0 || where.vertex >= 0 || !triangulation_.triangle(where.triangle).inside) return false;
    const auto& tri = triangulation_.triangle(where.triangle);
    if (on_a_vertex(tri, at.point)) return false;
    if (!has_pole_corner(t) && !clear_of_boundary(tri, q, 0.01 * longest_side(t))) return false;
    const int v = triangulation_.insert_at(q, where);
    if (v < 0) return false;
    add_vertex(v, -1, uv, at);
    return true;
  }

  void refine(PatchMesh& mesh) {
    std::vector<char> checked(static_cast<std::size_t>(triangulation_.triangle_count()), 0);
    std::deque<int> queue;
    for (int t = 0; t < triangulation_.triangle_count(); ++t) {
      if (triangulation_.triangle(t).inside) queue.push_back(t);
    }
    triangulation_.take_touched();
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      if (static_cast<std::size_t>(t) >= checked.size()) checked.resize(static_cast<std::size_t>(t) + 1, 0);
      if (checked[static_cast<std::size_t>(t)] || !triangulation_.triangle(t).inside) continue;
      checked[static_cast<std::size_t>(t)] = 1;
      const auto fix = needed(t);
      if (!fix) continue;
      if (triangulation_.vertex_count() >= options_.max_vertices) {
        mesh.at_vertex_limit = true;
        break;
      }
      if (!insert_refinement(t, fix->uv, fix->at) &&
          !(fix->centroid != fix->uv && insert_refinement(t, fix->centroid, sample(surface_, fix->centroid)))) {
        continue;
      }
      for (int changed : triangulation_.take_touched()) {
        if (static_cast<std::size_t>(changed) >= checked.size()) checked.resize(static_cast<std::size_t>(changed) + 1, 0);
        checked[static_cast<std::size_t>(changed)] = 0;
        queue.push_back(changed);
      }
    }
  }

  void collect(PatchMesh& mesh) const {
    std::vector<int> index(vertices_.size(), -1);
    for (int t = 0; t < triangulation_.triangle_count(); ++t) {
      const auto& tri = triangulation_.triangle(t);
      if (!tri.inside) continue;
      std::array<int, 3> out{};
      for (int i = 0; i < 3; ++i) {
        int& k = index[static_cast<std::size_t>(tri.v[static_cast<std::size_t>(i)])];
        if (k < 0) {
          k = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back(vertices_[static_cast<std::size_t>(tri.v[static_cast<std::size_t>(i)])]);
        }
        out[static_cast<std::size_t>(i)] = k;
      }
      mesh.triangles.push_back(out);
    }
  }

  const geom::NurbsSurface& surface_;
  const std::vector<std::vector<BoundaryPoint>>& loops_;
  const std::vector<Vec3>& positions_;
  PatchMeshOptions options_;
  geom::Box2 box_;
  DomainScale scale_;
  DomainTriangulation triangulation_;
  std::vector<PatchMesh::Vertex> vertices_;
  // For a point of a degenerate edge (a pole), the direction its edge runs in the domain (0:
  // along u, 1: along v), else -1. Its parameters are ambiguous along that direction: a
  // triangle reads them level with its other corners.
  std::vector<int> pole_axis_;
  std::vector<char> singular_;  // the surface has no proper normal at the vertex
  double cos_angle_ = std::cos(options_.angle_tolerance);
  // Triangles smaller than this (in the scaled domain) are left as they are: refinement
  // there would chase rounding, not the surface.
  double min_domain_area_ = std::pow(1e-12 * std::max(1e-300, scaled_box().diagonal()), 2);
};

}  // namespace

PatchMeshResult mesh_patch(const TrimmedPatch& patch, const std::vector<std::vector<BoundaryPoint>>& loops,
                           const std::vector<geom::Vec3>& positions, const PatchMeshOptions& options) {
  return PatchMesher(patch, loops, positions, options).run();
}

}  // namespace brep::tess
