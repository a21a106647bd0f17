#include "boolean/collinear_edges.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

#include "brep/validity.hpp"
#include "geom/line_segment.hpp"
#include "geom/segment_distance.hpp"

namespace brep::boolean {

namespace {

using geom::Vec2;
using geom::Vec3;

// A loop's vertex: the end of segment k, where segment k + 1 (cyclically) starts.
struct Corner {
  int patch = 0, loop = 0, k = 0;
  Vec3 point;
  bool straight = false;  // both segments there are one straight line in 2D and in 3D
  bool joinable = false;  // and no other edge meets there
};

bool is_line(const geom::NurbsCurve2& c) { return c.degree() == 1 && c.knots().size() == 4; }

Vec3 image(const TrimmedPatch& patch, const Vec2& uv) { return patch.surface.evaluate(uv.x(), uv.y()); }

// Whether the segments `run` of one loop (in order) lie on one line from the first's start to
// the last's end, in the domain within ptol and on the surface within tol (their ends and
// middles, and the joined line's image at quarters).
bool on_one_line(const TrimmedPatch& patch, const std::vector<const TrimSegment*>& run, double tol, double ptol) {
  const Vec2 a = run.front()->start(), b = run.back()->end();
  if ((b - a).norm() <= ptol) return false;
  const Vec3 pa = image(patch, a), pb = image(patch, b);
  if ((pb - pa).norm() <= tol) return false;
  for (const TrimSegment* s : run) {
    if (!is_line(s->curve) || (s->end() - s->start()).dot(b - a) <= 0.0) return false;
    const Vec2 middle = 0.5 * (s->start() + s->end());
    for (const Vec2& q : {s->start(), middle, s->end()}) {
      if (geom::distance_to_segment(q, a, b) > ptol || geom::distance_to_segment(image(patch, q), pa, pb) > tol) return false;
    }
  }
  for (double f : {0.25, 0.5, 0.75}) {
    if (geom::distance_to_segment(image(patch, a + f * (b - a)), pa, pb) > tol) return false;
  }
  return true;
}

std::vector<Corner> corners_of(const Solid& solid, double tol, double link_tol) {
  std::vector<Corner> out;
  for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
    const TrimmedPatch& patch = solid.patch(p);
    const double ptol = parametric_tolerance(patch.surface, link_tol);
    for (int l = 0; l < patch.region.size(); ++l) {
      const std::vector<TrimSegment>& segments = patch.region.loop(l).segments();
      const int n = static_cast<int>(segments.size());
      for (int k = 0; k < n; ++k) {
        const TrimSegment& s = segments[static_cast<std::size_t>(k)];
        const TrimSegment& next = segments[static_cast<std::size_t>((k + 1) % n)];
        Corner c{p, l, k, image(patch, s.end())};
        c.straight = n >= 3 && on_one_line(patch, {&s, &next}, tol, ptol);
        out.push_back(c);
      }
    }
  }
  // A corner no other edge meets is met by exactly one other face's corner there.
  std::vector<std::size_t> order(out.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return out[i].point.x() < out[j].point.x(); });
  for (std::size_t i = 0; i < order.size(); ++i) {
    Corner& c = out[order[i]];
    if (!c.straight) continue;
    std::vector<std::size_t> same;
    for (std::size_t j = i; j-- > 0 && c.point.x() - out[order[j]].point.x() <= link_tol;) same.push_back(order[j]);
    for (std::size_t j = i + 1; j < order.size() && out[order[j]].point.x() - c.point.x() <= link_tol; ++j) {
      same.push_back(order[j]);
    }
    same.erase(std::remove_if(same.begin(), same.end(),
                              [&](std::size_t j) { return (out[j].point - c.point).norm() > link_tol; }),
               same.end());
    c.joinable = same.size() == 1 && out[same[0]].patch != c.patch && out[same[0]].straight;
  }
  return out;
}

// The loop with the segments between joinable corners made one line each; nullopt when
// nothing changes.
std::optional<TrimLoop> joined_loop(const TrimmedPatch& patch, const TrimLoop& loop, const std::vector<bool>& joinable,
                                    double tol, double ptol) {
  const std::vector<TrimSegment>& segments = loop.segments();
  const int n = static_cast<int>(segments.size());
  int first = -1;  // a segment that starts at a corner kept
  for (int k = 0; k < n && first < 0; ++k) {
    if (!joinable[static_cast<std::size_t>((k + n - 1) % n)]) first = k;
  }
  if (first < 0) return std::nullopt;
  std::vector<TrimSegment> out;
  bool changed = false;
  for (int i = 0; i < n;) {
    std::vector<const TrimSegment*> run{&segments[static_cast<std::size_t>((first + i) % n)]};
    ++i;
    while (i < n && joinable[static_cast<std::size_t>((first + i - 1) % n)]) {
      run.push_back(&segments[static_cast<std::size_t>((first + i) % n)]);
      ++i;
    }
    if (run.size() > 1 && on_one_line(patch, run, tol, ptol)) {
      const double t0 = run.front()->curve.first_param();
      const Vec2 a = run.front()->start(), b = run.back()->end();
      out.push_back({geom::line_segment<2>(a, b, t0, t0 + (b - a).norm()), EdgeId{}});
      changed = true;
    } else {
      for (const TrimSegment* s : run) out.push_back({s->curve, EdgeId{}});
    }
  }
  if (!changed) return std::nullopt;
  return TrimLoop(std::move(out));
}

}  // namespace

Solid join_collinear_edges(const Solid& solid, double tol, double link_tol) {
  const std::vector<Corner> corners = corners_of(solid, tol, link_tol);
  if (std::none_of(corners.begin(), corners.end(), [](const Corner& c) { return c.joinable; })) return solid;
  std::vector<TrimmedPatch> patches = solid.patches();
  std::size_t at = 0;
  for (int p = 0; p < static_cast<int>(patches.size()); ++p) {
    TrimmedPatch& patch = patches[static_cast<std::size_t>(p)];
    const double ptol = parametric_tolerance(patch.surface, link_tol);
    for (int l = 0; l < patch.region.size(); ++l) {
      const int n = static_cast<int>(patch.region.loop(l).segments().size());
      std::vector<bool> joinable(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) joinable[static_cast<std::size_t>(k)] = corners[at + static_cast<std::size_t>(k)].joinable;
      at += static_cast<std::size_t>(n);
      if (std::optional<TrimLoop> joined = joined_loop(patch, patch.region.loop(l), joinable, tol, ptol)) {
        patch.region.nodes()[static_cast<std::size_t>(l)].loop = std::move(*joined);
      }
    }
  }
  Solid joined = link_by_geometry(std::move(patches), link_tol);
  Tolerance t;
  t.linear = tol;
  return check(joined, t).empty() ? joined : solid;
}

}  // namespace brep::boolean
