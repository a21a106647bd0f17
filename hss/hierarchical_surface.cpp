#include "hss/hierarchical_surface.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/splitting.hpp"

namespace brep::hss {

namespace {

using geom::Direction;
using geom::NurbsSurface;
using geom::Vec3;
using geom::Vec4;

// More splits than this per parent span would only be a typing error: 64 x 64 points per span.
constexpr int kMaxSplits = 64;

[[noreturn]] void fail(const std::string& message) { throw Error(ErrorCode::kInvalidArgument, message); }

std::vector<double> distinct_knots(const NurbsSurface& s, Direction d) {
  std::vector<double> k(s.knots(d).begin() + s.degree(d), s.knots(d).begin() + s.count(d) + 1);
  k.erase(std::unique(k.begin(), k.end()), k.end());
  return k;
}

// `splits - 1` knots evenly inside every span of s along d.
std::vector<double> splitting_knots(const NurbsSurface& s, Direction d, int splits) {
  const std::vector<double> k = distinct_knots(s, d);
  std::vector<double> out;
  for (std::size_t a = 0; a + 1 < k.size(); ++a) {
    for (int t = 1; t < splits; ++t) out.push_back(k[a] + (k[a + 1] - k[a]) * t / splits);
  }
  return out;
}

int movable_count(const NurbsSurface& s, Direction d, int splits) {
  const int spans = static_cast<int>(distinct_knots(s, d).size()) - 1;
  return s.count(d) + spans * (splits - 1) - 2 * s.degree(d);
}

// The splits along d: the requested number, checked, or the fewest that free two points.
int choose_splits(const NurbsSurface& piece, Direction d, int requested, int patch, const ParameterRect& rect) {
  const char* name = d == Direction::kU ? "u" : "v";
  if (requested == 0) {
    for (int s = 2; s <= kMaxSplits; ++s) {
      if (movable_count(piece, d, s) >= 2) return s;
    }
    fail(fmt::format("refine: rectangle {} of patch {} cannot be refined to free a control point along {}", rect.to_string(),
                     patch, name));
  }
  if (requested < 1 || requested > kMaxSplits) {
    fail(fmt::format("refine: {} splits along {} is outside [1, {}] (0 chooses automatically)", requested, name,
                     kMaxSplits));
  }
  const int movable = movable_count(piece, d, requested);
  if (movable < 1) {
    fail(fmt::format("refine: rectangle {} of patch {} cut {} times per span along {} has {} control points, all in the "
                     "fixed frame of {} on each side: split it more",
                     rect.to_string(), patch, requested, name, movable + 2 * piece.degree(d), piece.degree(d)));
  }
  return requested;
}

NurbsSurface restricted(const NurbsSurface& s, const ParameterRect& r) {
  return geom::segment(geom::segment(s, Direction::kU, r.u0, r.u1), Direction::kV, r.v0, r.v1);
}

}  // namespace

HierarchicalSurface::HierarchicalSurface(NurbsSurface base) : base_(std::move(base)) {
  if (base_.degree_u() < 1 || base_.degree_v() < 1) {
    fail(fmt::format("hierarchical surface: the base surface has degrees {} x {}; both must be at least 1",
                     base_.degree_u(), base_.degree_v()));
  }
  const ParameterRect whole{base_.first_u(), base_.last_u(), base_.first_v(), base_.last_v()};
  patches_.push_back(Node{.parent = -1,
                          .level = 0,
                          .rect = whole,
                          .inserted_u = {},
                          .inserted_v = {},
                          .offsets = std::vector<Vec4>(base_.homogeneous_points().size(), Vec4::Zero()),
                          .children = {},
                          .surface = base_});
}

const HierarchicalSurface::Node& HierarchicalSurface::node(int patch) const {
  if (patch < 0 || patch >= patch_count()) {
    fail(fmt::format("hierarchical surface: no patch {} (it has {})", patch, patch_count()));
  }
  return patches_[static_cast<std::size_t>(patch)];
}

HierarchicalSurface::Node& HierarchicalSurface::node(int patch) {
  return const_cast<Node&>(static_cast<const HierarchicalSurface&>(*this).node(patch));
}

int HierarchicalSurface::depth() const {
  int d = 0;
  for (const Node& n : patches_) d = std::max(d, n.level);
  return d;
}

ControlRange HierarchicalSurface::movable(int patch) const {
  const NurbsSurface& s = surface(patch);
  if (patch == 0) return {0, s.count_u(), 0, s.count_v()};
  const int p = s.degree_u();
  const int q = s.degree_v();
  return {p, s.count_u() - p, q, s.count_v() - q};
}

NurbsSurface HierarchicalSurface::refined_parent(const Node& n) const {
  if (n.parent < 0) return base_;
  NurbsSurface s = restricted(surface(n.parent), n.rect);
  if (!n.inserted_u.empty()) s = geom::refine_knots(s, Direction::kU, n.inserted_u);
  if (!n.inserted_v.empty()) s = geom::refine_knots(s, Direction::kV, n.inserted_v);
  return s;
}

void HierarchicalSurface::rebuild(int patch) {
  Node& n = node(patch);
  const NurbsSurface r = refined_parent(n);
  std::vector<Vec4> points = r.homogeneous_points();
  for (std::size_t k = 0; k < points.size(); ++k) points[k] += n.offsets[k];
  n.surface = NurbsSurface::from_homogeneous(r.degree_u(), r.degree_v(), r.knots_u(), r.knots_v(), r.count_u(),
                                             r.count_v(), std::move(points));
}

void HierarchicalSurface::rebuild_descendants(int patch) {
  std::vector<bool> below(patches_.size(), false);
  below[static_cast<std::size_t>(patch)] = true;
  for (int k = patch + 1; k < patch_count(); ++k) {
    if (!below[static_cast<std::size_t>(parent(k))]) continue;
    below[static_cast<std::size_t>(k)] = true;
    rebuild(k);
  }
}

ParameterRect HierarchicalSurface::snapped(int parent_patch, ParameterRect r) const {
  const ParameterRect& whole = rect(0);
  const double eps = kSnap * std::max(whole.width(), whole.height());
  std::vector<double> us, vs;
  auto add = [&](const ParameterRect& o) {
    us.insert(us.end(), {o.u0, o.u1});
    vs.insert(vs.end(), {o.v0, o.v1});
  };
  add(rect(parent_patch));
  for (int c : children(parent_patch)) add(rect(c));
  // The parent's knots too: a side a rounding away from a knot would leave a span of 1e-17.
  const NurbsSurface& s = surface(parent_patch);
  for (double k : distinct_knots(s, Direction::kU)) us.push_back(k);
  for (double k : distinct_knots(s, Direction::kV)) vs.push_back(k);
  auto snap = [eps](double& x, const std::vector<double>& to) {
    for (double t : to) {
      if (std::abs(x - t) <= eps) x = t;
    }
  };
  snap(r.u0, us);
  snap(r.u1, us);
  snap(r.v0, vs);
  snap(r.v1, vs);
  return r;
}

int HierarchicalSurface::refine(int parent_patch, const ParameterRect& requested, const Refinement& refinement) {
  const Node& p = node(parent_patch);
  if (!(std::isfinite(requested.u0) && std::isfinite(requested.u1) && std::isfinite(requested.v0) &&
        std::isfinite(requested.v1)) ||
      !(requested.u0 < requested.u1 && requested.v0 < requested.v1)) {
    fail(fmt::format("refine: rectangle {} is empty or not finite", requested.to_string()));
  }
  const ParameterRect target = snapped(parent_patch, requested);
  if (!(target.u0 < target.u1 && target.v0 < target.v1)) {
    fail(fmt::format("refine: rectangle {} is thinner than the snapping distance", requested.to_string()));
  }
  if (!p.rect.contains(target)) {
    fail(fmt::format("refine: rectangle {} leaves patch {}'s rectangle {}", target.to_string(), parent_patch,
                     p.rect.to_string()));
  }
  for (int c : p.children) {
    if (node(c).rect.overlaps(target)) {
      fail(fmt::format("refine: rectangle {} overlaps patch {} ({}), another level of patch {}", target.to_string(), c,
                       node(c).rect.to_string(), parent_patch));
    }
  }
  const NurbsSurface piece = restricted(p.surface, target);
  const int su = choose_splits(piece, Direction::kU, refinement.splits_u, parent_patch, target);
  const int sv = choose_splits(piece, Direction::kV, refinement.splits_v, parent_patch, target);
  Node child{.parent = parent_patch,
             .level = p.level + 1,
             .rect = target,
             .inserted_u = splitting_knots(piece, Direction::kU, su),
             .inserted_v = splitting_knots(piece, Direction::kV, sv),
             .offsets = {},
             .children = {},
             .surface = piece};
  child.surface = refined_parent(child);
  child.offsets.assign(child.surface.homogeneous_points().size(), Vec4::Zero());
  patches_.push_back(std::move(child));
  const int index = patch_count() - 1;
  node(parent_patch).children.push_back(index);
  return index;
}

void HierarchicalSurface::check_movable(int patch, int i, int j) const {
  const NurbsSurface& s = surface(patch);
  if (i < 0 || j < 0 || i >= s.count_u() || j >= s.count_v()) {
    fail(fmt::format("edit: patch {} has a {} x {} control net; there is no point ({}, {})", patch, s.count_u(),
                     s.count_v(), i, j));
  }
  const ControlRange m = movable(patch);
  if (!m.contains(i, j)) {
    fail(fmt::format("edit: control point ({}, {}) of patch {} lies in the fixed frame (movable: i in [{}, {}), j in "
                     "[{}, {})); moving it would break the continuity with the level around the patch",
                     i, j, patch, m.i0, m.i1, m.j0, m.j1));
  }
}

// Callers have checked that (i, j) is movable.
void HierarchicalSurface::set_homogeneous(int patch, int i, int j, const Vec4& target) {
  if (!target.allFinite()) fail(fmt::format("edit: control point ({}, {}) of patch {}: a coordinate is not finite", i, j, patch));
  if (!(target[3] > 0.0)) {
    fail(fmt::format("edit: weight {} for control point ({}, {}) of patch {} is not positive", target[3], i, j, patch));
  }
  const std::vector<Node> before = patches_;
  try {
    Node& n = node(patch);
    const NurbsSurface r = refined_parent(n);
    n.offsets[static_cast<std::size_t>(i * r.count_v() + j)] = target - r.homogeneous_point(i, j);
    rebuild(patch);
    rebuild_descendants(patch);
  } catch (...) {
    patches_ = before;  // a descendant's weight went non-positive: nothing changes
    throw;
  }
}

void HierarchicalSurface::set_control_point(int patch, int i, int j, const Vec3& position, std::optional<double> weight) {
  check_movable(patch, i, j);
  const double w = weight.value_or(surface(patch).weight(i, j));
  set_homogeneous(patch, i, j, Vec4(w * position.x(), w * position.y(), w * position.z(), w));
}

void HierarchicalSurface::move_control_point(int patch, int i, int j, const Vec3& displacement) {
  check_movable(patch, i, j);
  set_control_point(patch, i, j, surface(patch).control_point(i, j) + displacement);
}

void HierarchicalSurface::set_weight(int patch, int i, int j, double weight) {
  check_movable(patch, i, j);
  set_control_point(patch, i, j, surface(patch).control_point(i, j), weight);
}

int HierarchicalSurface::patch_at(double u, double v) const {
  const geom::Vec2 p(u, v);
  if (!patches_.front().rect.contains(p)) {
    fail(fmt::format("hierarchical surface: ({}, {}) lies outside the domain {}", u, v, patches_.front().rect.to_string()));
  }
  int at = 0;
  for (bool deeper = true; deeper;) {
    deeper = false;
    for (int c : children(at)) {
      if (rect(c).contains(p)) {
        at = c;
        deeper = true;
        break;
      }
    }
  }
  return at;
}

Vec3 HierarchicalSurface::evaluate(double u, double v) const { return surface(patch_at(u, v)).evaluate(u, v); }

}  // namespace brep::hss
