#include "tess/domain_triangulation.hpp"

#include <algorithm>
#include <deque>
#include <optional>

#include "tess/predicates.hpp"

namespace brep::tess {

namespace {

constexpr int next(int i) { return i == 2 ? 0 : i + 1; }
constexpr int prev(int i) { return i == 0 ? 2 : i - 1; }

int index_of(const DomainTriangulation::Triangle& t, int v) {
  for (int i = 0; i < 3; ++i) {
    if (t.v[static_cast<std::size_t>(i)] == v) return i;
  }
  return -1;
}

}  // namespace

DomainTriangulation::DomainTriangulation(const geom::Box2& bounds) {
  const geom::Vec2 c = bounds.is_empty() ? geom::Vec2::Zero() : bounds.center();
  const double size = bounds.is_empty() ? 1.0 : std::max(bounds.extent().maxCoeff(), 1e-300);
  // Far enough that the frame's circumcircles never decide between the domain's own points.
  const double m = 1e4 * size;
  points_ = {c + geom::Vec2(-2.0 * m, -m), c + geom::Vec2(2.0 * m, -m), c + geom::Vec2(0.0, 2.0 * m)};
  vertex_triangle_ = {0, 0, 0};
  Triangle t;
  t.v = {0, 1, 2};
  triangles_.push_back(t);
}

int DomainTriangulation::add_triangle(const Triangle& t) {
  triangles_.push_back(t);
  const int index = static_cast<int>(triangles_.size()) - 1;
  touched_.push_back(index);
  for (int v : t.v) vertex_triangle_[static_cast<std::size_t>(v)] = index;
  return index;
}

void DomainTriangulation::set(int t, const Triangle& tri) {
  triangles_[static_cast<std::size_t>(t)] = tri;
  touched_.push_back(t);
  for (int v : tri.v) vertex_triangle_[static_cast<std::size_t>(v)] = t;
}

void DomainTriangulation::replace_neighbour(int t, int old_neighbour, int new_neighbour) {
  if (t < 0) return;
  for (int& n : triangles_[static_cast<std::size_t>(t)].n) {
    if (n == old_neighbour) {
      n = new_neighbour;
      return;
    }
  }
}

int DomainTriangulation::edge_index(int t, int neighbour) const {
  const Triangle& tri = triangle(t);
  for (int i = 0; i < 3; ++i) {
    if (tri.n[static_cast<std::size_t>(i)] == neighbour) return i;
  }
  return -1;
}

DomainTriangulation::Location DomainTriangulation::locate(const geom::Vec2& p, int hint) const {
  int t = (hint >= 0 && hint < triangle_count()) ? hint : 0;
  const int max_steps = 64 + 4 * triangle_count();
  auto inside_of = [&](int ti) -> std::optional<Location> {
    const Triangle& tri = triangle(ti);
    int on_edge = -1;
    for (int i = 0; i < 3; ++i) {
      const int o = orient(point(tri.v[static_cast<std::size_t>(next(i))]), point(tri.v[static_cast<std::size_t>(prev(i))]), p);
      if (o < 0) return std::nullopt;
      if (o == 0) on_edge = i;
    }
    for (int v : tri.v) {
      if (point(v) == p) return Location{ti, -1, v};
    }
    return Location{ti, on_edge, -1};
  };
  for (int step = 0; step < max_steps; ++step) {
    const Triangle& tri = triangle(t);
    int to = -2;
    for (int k = 0; k < 3; ++k) {
      const int i = (k + step) % 3;
      const int a = tri.v[static_cast<std::size_t>(next(i))];
      const int b = tri.v[static_cast<std::size_t>(prev(i))];
      if (orient(point(a), point(b), p) < 0) {
        to = tri.n[static_cast<std::size_t>(i)];
        break;
      }
    }
    if (to == -2) return *inside_of(t);
    if (to < 0) return {};
    t = to;
  }
  // A walk can circle in a constrained triangulation; a scan always answers.
  for (int ti = 0; ti < triangle_count(); ++ti) {
    if (auto loc = inside_of(ti)) return *loc;
  }
  return {};
}

int DomainTriangulation::insert(const geom::Vec2& p, int hint) { return insert_at(p, locate(p, hint)); }

int DomainTriangulation::insert_at(const geom::Vec2& p, const Location& where) {
  if (where.triangle < 0) return -1;
  if (where.vertex >= 0) return where.vertex;
  if (where.edge >= 0) {
    const Triangle& tri = triangle(where.triangle);
    if (tri.fixed[static_cast<std::size_t>(where.edge)] || tri.n[static_cast<std::size_t>(where.edge)] < 0) return -1;
  }
  points_.push_back(p);
  vertex_triangle_.push_back(where.triangle);
  const int v = vertex_count() - 1;
  if (where.edge >= 0) {
    split_edge(where.triangle, where.edge, v);
  } else {
    split_triangle(where.triangle, v);
  }
  return v;
}

int DomainTriangulation::split_triangle(int t, int p) {
  const Triangle old = triangle(t);
  const auto [a, b, c] = old.v;
  const int t1 = triangle_count();
  const int t2 = t1 + 1;
  Triangle n0, n1, n2;
  n0.v = {p, b, c};
  n0.n = {old.n[0], t1, t2};
  n0.fixed = {old.fixed[0], false, false};
  n1.v = {p, c, a};
  n1.n = {old.n[1], t2, t};
  n1.fixed = {old.fixed[1], false, false};
  n2.v = {p, a, b};
  n2.n = {old.n[2], t, t1};
  n2.fixed = {old.fixed[2], false, false};
  n0.inside = n1.inside = n2.inside = old.inside;
  set(t, n0);
  add_triangle(n1);
  add_triangle(n2);
  replace_neighbour(old.n[1], t, t1);
  replace_neighbour(old.n[2], t, t2);
  legalize_stack_ = {{t, 0}, {t1, 0}, {t2, 0}};
  legalize(t);
  return t;
}

int DomainTriangulation::split_edge(int t, int i, int p) {
  const Triangle old_t = triangle(t);
  const int u = old_t.n[static_cast<std::size_t>(i)];
  const Triangle old_u = triangle(u);
  const int j = edge_index(u, t);
  const auto at = [](const Triangle&, int k) { return static_cast<std::size_t>(k); };
  const int a = old_t.v[at(old_t, i)];
  const int b = old_t.v[at(old_t, next(i))];
  const int c = old_t.v[at(old_t, prev(i))];
  const int d = old_u.v[at(old_u, j)];
  const int n_ca = old_t.n[at(old_t, next(i))], n_ab = old_t.n[at(old_t, prev(i))];
  const bool f_ca = old_t.fixed[at(old_t, next(i))], f_ab = old_t.fixed[at(old_t, prev(i))];
  const bool f_bc = old_t.fixed[at(old_t, i)];
  const int n_bd = old_u.n[at(old_u, next(j))], n_dc = old_u.n[at(old_u, prev(j))];
  const bool f_bd = old_u.fixed[at(old_u, next(j))], f_dc = old_u.fixed[at(old_u, prev(j))];
  const int t1 = triangle_count();
  const int u1 = t1 + 1;
  Triangle t0n, t1n, u0n, u1n;
  t0n.v = {p, a, b};
  t0n.n = {n_ab, u1, t1};
  t0n.fixed = {f_ab, f_bc, false};
  t1n.v = {p, c, a};
  t1n.n = {n_ca, t, u};
  t1n.fixed = {f_ca, false, f_bc};
  u0n.v = {p, d, c};
  u0n.n = {n_dc, t1, u1};
  u0n.fixed = {f_dc, f_bc, false};
  u1n.v = {p, b, d};
  u1n.n = {n_bd, u, t};
  u1n.fixed = {f_bd, false, f_bc};
  t0n.inside = t1n.inside = old_t.inside;
  u0n.inside = u1n.inside = old_u.inside;
  set(t, t0n);
  set(u, u0n);
  add_triangle(t1n);
  add_triangle(u1n);
  replace_neighbour(n_ca, t, t1);
  replace_neighbour(n_bd, u, u1);
  legalize_stack_ = {{t, 0}, {t1, 0}, {u, 0}, {u1, 0}};
  legalize(t);
  return t;
}

void DomainTriangulation::flip(int t, int i) {
  const Triangle old_t = triangle(t);
  const int u = old_t.n[static_cast<std::size_t>(i)];
  const Triangle old_u = triangle(u);
  const int j = edge_index(u, t);
  const auto k = [](int x) { return static_cast<std::size_t>(x); };
  const int p = old_t.v[k(i)], b = old_t.v[k(next(i))], c = old_t.v[k(prev(i))];
  const int d = old_u.v[k(j)];
  const int n_cp = old_t.n[k(next(i))], n_pb = old_t.n[k(prev(i))];
  const bool f_cp = old_t.fixed[k(next(i))], f_pb = old_t.fixed[k(prev(i))];
  const int n_bd = old_u.n[k(next(j))], n_dc = old_u.n[k(prev(j))];
  const bool f_bd = old_u.fixed[k(next(j))], f_dc = old_u.fixed[k(prev(j))];
  Triangle tn, un;
  tn.v = {p, b, d};
  tn.n = {n_bd, u, n_pb};
  tn.fixed = {f_bd, false, f_pb};
  un.v = {p, d, c};
  un.n = {n_dc, n_cp, t};
  un.fixed = {f_dc, f_cp, false};
  tn.inside = un.inside = old_t.inside;
  set(t, tn);
  set(u, un);
  replace_neighbour(n_bd, u, t);
  replace_neighbour(n_cp, t, u);
}

bool DomainTriangulation::convex_quad(int t, int i) const {
  const Triangle& tri = triangle(t);
  const int u = tri.n[static_cast<std::size_t>(i)];
  if (u < 0) return false;
  const int d = triangle(u).v[static_cast<std::size_t>(edge_index(u, t))];
  const geom::Vec2& p = point(tri.v[static_cast<std::size_t>(i)]);
  return orient(p, point(tri.v[static_cast<std::size_t>(next(i))]), point(d)) > 0 &&
         orient(p, point(d), point(tri.v[static_cast<std::size_t>(prev(i))])) > 0;
}

// Lawson flips from the stacked triangles, whose edge 0 is opposite the new point.
void DomainTriangulation::legalize(int start) {
  last_ = start;
  // Each flip removes an illegal edge for good; the bound only guards against a defect.
  int budget = 64 + 16 * triangle_count();
  while (!legalize_stack_.empty() && budget-- > 0) {
    const int t = legalize_stack_.back()[0];
    legalize_stack_.pop_back();
    const Triangle& tri = triangle(t);
    if (tri.fixed[0] || tri.n[0] < 0) continue;
    const int u = tri.n[0];
    const int d = triangle(u).v[static_cast<std::size_t>(edge_index(u, t))];
    if (in_circle(point(tri.v[0]), point(tri.v[1]), point(tri.v[2]), point(d)) <= 0) continue;
    flip(t, 0);
    legalize_stack_.push_back({t, 0});
    legalize_stack_.push_back({u, 0});
  }
  legalize_stack_.clear();
}

std::array<int, 2> DomainTriangulation::find_edge(int a, int b) const {
  const int start = vertex_triangle_[static_cast<std::size_t>(a)];
  // Counter-clockwise around a, then clockwise from the start if the ring is open.
  for (int direction = 0; direction < 2; ++direction) {
    int t = start;
    for (int steps = 0; steps <= triangle_count() && t >= 0; ++steps) {
      const Triangle& tri = triangle(t);
      const int i = index_of(tri, a);
      if (i < 0) return {-1, -1};
      if (tri.v[static_cast<std::size_t>(next(i))] == b) return {t, prev(i)};
      t = tri.n[static_cast<std::size_t>(direction == 0 ? next(i) : prev(i))];
      if (t == start) break;
    }
    if (t == start) break;
  }
  return {-1, -1};
}

DomainTriangulation::ConstraintStatus DomainTriangulation::constrain(int a, int b) {
  return constrain_recursive(a, b, 0);
}

DomainTriangulation::ConstraintStatus DomainTriangulation::constrain_recursive(int a, int b, int depth) {
  if (a == b) return ConstraintStatus::kOk;
  if (depth > 64) return ConstraintStatus::kNotRecovered;
  auto fix = [&](int t, int i) {
    triangles_[static_cast<std::size_t>(t)].fixed[static_cast<std::size_t>(i)] = true;
    const int u = triangle(t).n[static_cast<std::size_t>(i)];
    if (u >= 0) triangles_[static_cast<std::size_t>(u)].fixed[static_cast<std::size_t>(edge_index(u, t))] = true;
    constraints_.push_back({a, b});
    return ConstraintStatus::kOk;
  };
  if (const auto e = find_edge(a, b); e[0] >= 0) return fix(e[0], e[1]);
  if (const auto e = find_edge(b, a); e[0] >= 0) return fix(e[0], e[1]);

  const geom::Vec2& pa = point(a);
  const geom::Vec2& pb = point(b);
  auto on_segment = [&](int w) { return orient(pa, pb, point(w)) == 0 && (point(w) - pa).dot(pb - pa) > 0.0; };
  auto split_at = [&](int w) {
    const ConstraintStatus s = constrain_recursive(a, w, depth + 1);
    return s == ConstraintStatus::kOk ? constrain_recursive(w, b, depth + 1) : s;
  };

  // The triangle at a whose far edge the segment crosses: x right of a->b, y left.
  int t = vertex_triangle_[static_cast<std::size_t>(a)];
  int x = -1, y = -1, crossed = -1;
  for (int steps = 0; steps <= triangle_count(); ++steps) {
    const Triangle& tri = triangle(t);
    const int i = index_of(tri, a);
    const int vx = tri.v[static_cast<std::size_t>(next(i))];
    const int vy = tri.v[static_cast<std::size_t>(prev(i))];
    if (on_segment(vx)) return split_at(vx);
    if (on_segment(vy)) return split_at(vy);
    if (orient(pa, pb, point(vx)) < 0 && orient(pa, pb, point(vy)) > 0) {
      x = vx;
      y = vy;
      crossed = i;
      break;
    }
    t = tri.n[static_cast<std::size_t>(next(i))];
    if (t < 0 || t == vertex_triangle_[static_cast<std::size_t>(a)]) return ConstraintStatus::kNotRecovered;
  }
  if (crossed < 0) return ConstraintStatus::kNotRecovered;

  std::deque<std::array<int, 2>> crossings;
  for (int steps = 0; steps <= triangle_count(); ++steps) {
    const Triangle& tri = triangle(t);
    if (tri.fixed[static_cast<std::size_t>(crossed)]) {
      crossed_ = {x, y};
      return ConstraintStatus::kCrossesConstraint;
    }
    crossings.push_back({x, y});
    const int u = tri.n[static_cast<std::size_t>(crossed)];
    if (u < 0) return ConstraintStatus::kNotRecovered;
    const Triangle& next_tri = triangle(u);
    const int j = edge_index(u, t);
    const int w = next_tri.v[static_cast<std::size_t>(j)];
    if (w == b) break;
    const int ow = orient(pa, pb, point(w));
    if (ow == 0) return split_at(w);
    // next_tri is (w, y, x) from j.
    if (ow < 0) {
      x = w;
      crossed = prev(j);
    } else {
      y = w;
      crossed = next(j);
    }
    t = u;
  }

  std::vector<std::array<int, 2>> created;
  const std::size_t budget = 100 + 20 * crossings.size() * crossings.size();
  for (std::size_t iteration = 0; !crossings.empty() && iteration < budget; ++iteration) {
    const auto edge = crossings.front();
    crossings.pop_front();
    auto e = find_edge(edge[0], edge[1]);
    if (e[0] < 0) e = find_edge(edge[1], edge[0]);
    if (e[0] < 0) continue;
    if (!convex_quad(e[0], e[1])) {
      crossings.push_back(edge);
      continue;
    }
    const int p = triangle(e[0]).v[static_cast<std::size_t>(e[1])];
    const int u = triangle(e[0]).n[static_cast<std::size_t>(e[1])];
    const int d = triangle(u).v[static_cast<std::size_t>(edge_index(u, e[0]))];
    flip(e[0], e[1]);
    if (orient(pa, pb, point(p)) * orient(pa, pb, point(d)) < 0) {
      crossings.push_back({p, d});
    } else {
      created.push_back({p, d});
    }
  }
  if (!crossings.empty()) return ConstraintStatus::kNotRecovered;
  restore_delaunay(created, a, b);
  if (const auto e = find_edge(a, b); e[0] >= 0) return fix(e[0], e[1]);
  if (const auto e = find_edge(b, a); e[0] >= 0) return fix(e[0], e[1]);
  return ConstraintStatus::kNotRecovered;
}

void DomainTriangulation::restore_delaunay(std::vector<std::array<int, 2>>& edges, int a, int b) {
  bool changed = true;
  for (int round = 0; changed && round < 64; ++round) {
    changed = false;
    for (auto& edge : edges) {
      if ((edge[0] == a && edge[1] == b) || (edge[0] == b && edge[1] == a)) continue;
      auto e = find_edge(edge[0], edge[1]);
      if (e[0] < 0) e = find_edge(edge[1], edge[0]);
      if (e[0] < 0) continue;
      const Triangle& tri = triangle(e[0]);
      if (tri.fixed[static_cast<std::size_t>(e[1])] || tri.n[static_cast<std::size_t>(e[1])] < 0) continue;
      const int u = tri.n[static_cast<std::size_t>(e[1])];
      const int d = triangle(u).v[static_cast<std::size_t>(edge_index(u, e[0]))];
      if (in_circle(point(tri.v[0]), point(tri.v[1]), point(tri.v[2]), point(d)) <= 0) continue;
      if (!convex_quad(e[0], e[1])) continue;
      const int p = tri.v[static_cast<std::size_t>(e[1])];
      flip(e[0], e[1]);
      edge = {p, d};
      changed = true;
    }
  }
}

bool DomainTriangulation::mark_inside() {
  enum : char { kUnknown, kIn, kOut };
  std::vector<char> state(triangles_.size(), kUnknown);
  std::vector<int> queue;
  auto assign = [&](int t, char s) {
    if (t < 0) return true;
    char& current = state[static_cast<std::size_t>(t)];
    if (current == kUnknown) {
      current = s;
      queue.push_back(t);
      return true;
    }
    return current == s;
  };
  for (const auto& c : constraints_) {
    const auto e = find_edge(c[0], c[1]);
    if (e[0] < 0) return false;
    if (!assign(e[0], kIn) || !assign(triangle(e[0]).n[static_cast<std::size_t>(e[1])], kOut)) return false;
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int t = queue[q];
    const Triangle& tri = triangle(t);
    for (int i = 0; i < 3; ++i) {
      if (tri.fixed[static_cast<std::size_t>(i)]) continue;
      if (!assign(tri.n[static_cast<std::size_t>(i)], state[static_cast<std::size_t>(t)])) return false;
    }
  }
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    Triangle& tri = triangles_[t];
    tri.inside = state[t] == kIn;
    if (tri.inside && std::any_of(tri.v.begin(), tri.v.end(), is_frame_vertex)) return false;
  }
  return true;
}

}  // namespace brep::tess
