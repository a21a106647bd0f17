#include "render/ray_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "brep/trimmed_patch.hpp"
#include "geom/bounds.hpp"
#include "geom/splitting.hpp"

namespace brep::render {

namespace {

using geom::Vec2;
using geom::Vec3;

// Subdivision levels per Bezier piece: 2^16 leaves at most, whatever the flatness asked.
constexpr int kMaxDepth = 16;
constexpr int kLeavesPerNode = 2;

// Entry and exit of the line through a box, or false when it misses [t0, t1].
bool slab(const geom::Box3& b, const Vec3& origin, const Vec3& inverse, double t0, double t1, double& enter) {
  for (int k = 0; k < 3; ++k) {
    double a = (b.min[k] - origin[k]) * inverse[k];
    double c = (b.max[k] - origin[k]) * inverse[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  enter = t0;
  return true;
}

// Moller-Trumbore: the line parameter and barycentric coordinates of the hit, if any.
bool triangle_hit(const pmc::Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c, double& t, double& b1, double& b2) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = ray.direction.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Vec3 s = ray.origin - a;
  b1 = s.dot(p) * inv;
  // Slack across the triangle's sides: leaves of different depths meet with T-junctions whose
  // cracks (narrower than the flatness) must not let rays through; Newton puts the hit on the
  // exact surface anyway.
  constexpr double kSlack = 0.05;
  if (b1 < -kSlack || b1 > 1.0 + kSlack) return false;
  const Vec3 q = s.cross(e1);
  b2 = ray.direction.dot(q) * inv;
  if (b2 < -kSlack || b1 + b2 > 1.0 + kSlack) return false;
  t = e2.dot(q) * inv;
  return true;
}

}  // namespace

RayScene::RayScene(const Model& model, double flatness) {
  for (const std::vector<Solid>* group : {&model.solids, &model.open_shells}) {
    for (const Solid& solid : *group) {
      for (const TrimmedPatch& patch : solid.patches()) {
        const geom::NurbsSurface& s = patch.surface;
        geom::Box2 domain;
        for (const CsgNode& node : patch.region.nodes()) domain.extend(node.loop.bounds());
        if (domain.is_empty()) {
          domain.extend(Vec2(s.first_u(), s.first_v()));
          domain.extend(Vec2(s.last_u(), s.last_v()));
        }
        faces_.push_back({&patch, TrimGrid(patch.region, domain, parametric_tolerance(s, 1e-9 * (1.0 + geom::tight_box(s).diagonal())))});
      }
    }
  }
  for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
    for (const geom::BezierPatch& piece : geom::bezier_patches(faces_[static_cast<std::size_t>(f)].patch->surface)) {
      add_leaves(f, piece, flatness, 0);
    }
  }
  for (const geom::Box3& b : leaf_boxes_) bounds_.extend(b);
  order_.resize(leaves_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  if (!leaves_.empty()) build(0, static_cast<int>(leaves_.size()));
}

void RayScene::add_leaves(int face, const geom::BezierPatch& piece, double flatness, int depth) {
  geom::Box2 rect;
  rect.extend(Vec2(piece.u0(), piece.v0()));
  rect.extend(Vec2(piece.u1(), piece.v1()));
  if (faces_[static_cast<std::size_t>(face)].trims.outside(rect)) return;  // trimmed away
  if (depth < kMaxDepth && piece.flatness() > flatness) {
    // Halve across the longer side in space, so that leaves stay round.
    const int p = piece.degree_u(), q = piece.degree_v();
    const double along_u = (piece.control_point(p, 0) - piece.control_point(0, 0)).norm() +
                           (piece.control_point(p, q) - piece.control_point(0, q)).norm();
    const double along_v = (piece.control_point(0, q) - piece.control_point(0, 0)).norm() +
                           (piece.control_point(p, q) - piece.control_point(p, 0)).norm();
    const bool split_u = along_u >= along_v;
    const auto [a, b] = split_u ? piece.split(geom::Direction::kU, 0.5 * (piece.u0() + piece.u1()))
                                : piece.split(geom::Direction::kV, 0.5 * (piece.v0() + piece.v1()));
    add_leaves(face, a, flatness, depth + 1);
    add_leaves(face, b, flatness, depth + 1);
    return;
  }
  const int p = piece.degree_u(), q = piece.degree_v();
  leaves_.push_back({face, piece.control_point(0, 0), piece.control_point(p, 0), piece.control_point(0, q),
                     piece.control_point(p, q), piece.u0(), piece.u1(), piece.v0(), piece.v1()});
  // The control net's box holds the piece; the leaf's two triangles lie in it too.
  leaf_boxes_.push_back(piece.control_box().inflated(1e-12 * (1.0 + piece.control_box().diagonal())));
}

int RayScene::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  geom::Box3 box, centres;
  for (int i = first; i < first + count; ++i) {
    const geom::Box3& b = leaf_boxes_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    box.extend(b);
    centres.extend(b.center());
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (count <= kLeavesPerNode) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  int axis = 0;
  centres.extent().maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count, [&](int a, int b) {
    return leaf_boxes_[static_cast<std::size_t>(a)].center()[axis] < leaf_boxes_[static_cast<std::size_t>(b)].center()[axis];
  });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

bool RayScene::hit_leaf(const Leaf& leaf, const pmc::Ray& ray, double t_min, double& best, SceneHit& out) const {
  double t = 0.0, b1 = 0.0, b2 = 0.0;
  Vec2 f;  // the hit's place in the leaf, (0..1, 0..1)
  if (triangle_hit(ray, leaf.p00, leaf.p10, leaf.p11, t, b1, b2)) {
    f = Vec2(b1 + b2, b2);
  } else if (triangle_hit(ray, leaf.p00, leaf.p11, leaf.p01, t, b1, b2)) {
    f = Vec2(b1, b1 + b2);
  } else {
    return false;
  }
  const Face& face = faces_[static_cast<std::size_t>(leaf.face)];
  const geom::NurbsSurface& s = face.patch->surface;
  const double u_leaf = leaf.u0 + f.x() * (leaf.u1 - leaf.u0), v_leaf = leaf.v0 + f.y() * (leaf.v1 - leaf.v0);
  const double t_leaf = t;
  double u = u_leaf, v = v_leaf;
  // Newton on S(u, v) = o + t d from the leaf's estimate, kept in the surface's domain.
  geom::SurfaceD1 d = s.evaluate_d1(u, v);
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Vec3 r = d.point - ray.at(t);
    const Vec3 nd = -ray.direction;
    const double det = d.du.dot(d.dv.cross(nd));
    if (!(std::abs(det) > 1e-300)) break;
    const double du = -r.dot(d.dv.cross(nd)) / det;
    const double dv = -d.du.dot(r.cross(nd)) / det;
    const double dt = -d.du.dot(d.dv.cross(r)) / det;
    u = std::clamp(u + du, s.first_u(), s.last_u());
    v = std::clamp(v + dv, s.first_v(), s.last_v());
    t += dt;
    d = s.evaluate_d1(u, v);
    if (std::abs(du) + std::abs(dv) < 1e-14 * (1.0 + std::abs(u) + std::abs(v))) break;
  }
  // Newton wandering far off its leaf has found another sheet (or none): the leaf's own
  // estimate, within the flatness of the surface, stands instead.
  const double su = 0.5 * (leaf.u1 - leaf.u0), sv = 0.5 * (leaf.v1 - leaf.v0);
  if (std::abs(u - 0.5 * (leaf.u0 + leaf.u1)) > 2.0 * su || std::abs(v - 0.5 * (leaf.v0 + leaf.v1)) > 2.0 * sv ||
      !std::isfinite(t)) {
    t = t_leaf;
    u = u_leaf;
    v = v_leaf;
    d = s.evaluate_d1(u, v);
  }
  if (!(t > t_min) || !(t < best)) return false;
  if (!face.trims.contains(Vec2(u, v))) return false;
  Vec3 n = d.du.cross(d.dv);
  const double len = n.norm();
  n = len > 0.0 ? Vec3(n / len) : s.normal(u, v);
  if (face.patch->reversed) n = -n;
  best = t;
  out = {t, leaf.face, Vec2(u, v), d.point, n};
  return true;
}

std::optional<SceneHit> RayScene::nearest(const pmc::Ray& ray, double t_min) const {
  if (nodes_.empty()) return std::nullopt;
  const Vec3 inverse = ray.direction.cwiseInverse();
  double best = std::numeric_limits<double>::infinity();
  SceneHit hit;
  bool found = false;
  std::array<std::pair<int, double>, 64> stack;
  int top = 0;
  double enter = 0.0;
  if (!slab(nodes_[0].box, ray.origin, inverse, t_min, best, enter)) return std::nullopt;
  stack[static_cast<std::size_t>(top++)] = {0, enter};
  while (top > 0) {
    const auto [index, entry] = stack[static_cast<std::size_t>(--top)];
    if (entry > best) continue;
    const Node& node = nodes_[static_cast<std::size_t>(index)];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        found |= hit_leaf(leaves_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])], ray, t_min, best, hit);
      }
      continue;
    }
    double ea = 0.0, eb = 0.0;
    const bool a = slab(nodes_[static_cast<std::size_t>(node.left)].box, ray.origin, inverse, t_min, best, ea);
    const bool b = slab(nodes_[static_cast<std::size_t>(node.right)].box, ray.origin, inverse, t_min, best, eb);
    // The nearer child is popped first. The depth of a median-split tree bounds the stack.
    if (a && b) {
      const bool left_first = ea <= eb;
      stack[static_cast<std::size_t>(top++)] = left_first ? std::pair{node.right, eb} : std::pair{node.left, ea};
      stack[static_cast<std::size_t>(top++)] = left_first ? std::pair{node.left, ea} : std::pair{node.right, eb};
    } else if (a) {
      stack[static_cast<std::size_t>(top++)] = {node.left, ea};
    } else if (b) {
      stack[static_cast<std::size_t>(top++)] = {node.right, eb};
    }
  }
  if (!found) return std::nullopt;
  return hit;
}

}  // namespace brep::render
