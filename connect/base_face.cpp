#include "connect/base_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/unrolled_face.hpp"
#include "geom/segment_distance.hpp"
#include "geom/splitting.hpp"

namespace brep::connect {

namespace {

using geom::Vec2;

// How closely a face's first and last columns must agree (relative to its net) for it to count
// as closed in u.
constexpr double kClosure = 1e-12;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether segments pq and rs cross or touch (orientations; collinear overlaps count).
bool segments_meet(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s, double tol) {
  const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p);
  const double d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
  const double scale = tol * std::max((q - p).norm(), (s - r).norm());
  if (((d1 > scale && d2 < -scale) || (d1 < -scale && d2 > scale)) &&
      ((d3 > scale && d4 < -scale) || (d3 < -scale && d4 > scale))) {
    return true;
  }
  auto near_segment = [tol](const Vec2& x, const Vec2& a, const Vec2& b) { return geom::distance_to_segment(x, a, b) <= tol; };
  return near_segment(r, p, q) || near_segment(s, p, q) || near_segment(p, r, s) || near_segment(q, r, s);
}

// The first pair of sides (i, j), in that order, of the closed polygon `p` (its last vertex its
// first again) that meet other than at the vertex neighbours share. The sides are swept in the
// order of their boxes' least x, each tested against the later ones whose boxes reach it
// (within tol): not every pair, as a polygon of many vertices would need.
std::optional<std::pair<std::size_t, std::size_t>> first_crossing(const std::vector<Vec2>& p, double tol) {
  const std::size_t n = p.size() - 1;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  auto low_x = [&](std::size_t i) { return std::min(p[i].x(), p[i + 1].x()); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return low_x(a) < low_x(b); });
  std::optional<std::pair<std::size_t, std::size_t>> first;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    const double high_x = std::max(p[i].x(), p[i + 1].x()) + tol;
    const double low_y = std::min(p[i].y(), p[i + 1].y()) - tol, high_y = std::max(p[i].y(), p[i + 1].y()) + tol;
    for (std::size_t b = a + 1; b < n && low_x(order[b]) <= high_x; ++b) {
      const std::size_t j = order[b];
      if (std::max(p[j].y(), p[j + 1].y()) < low_y || std::min(p[j].y(), p[j + 1].y()) > high_y) continue;
      const std::size_t lo = std::min(i, j), hi = std::max(i, j);
      if (hi - lo < 2 || (lo == 0 && hi == n - 1)) continue;  // neighbours, also through the closing side
      if (first && std::pair{lo, hi} >= *first) continue;
      if (segments_meet(p[lo], p[lo + 1], p[hi], p[hi + 1], tol)) first = std::pair{lo, hi};
    }
  }
  return first;
}

// The curves of every loop of the patch but `loop`.
std::vector<geom::NurbsCurve2> other_loops(const TrimmedPatch& patch, int loop) {
  std::vector<geom::NurbsCurve2> out;
  for (int l = 0; l < patch.region.size(); ++l) {
    if (l == loop) continue;
    for (const TrimSegment& s : patch.region.loop(l).segments()) out.push_back(s.curve);
  }
  return out;
}

}  // namespace

BaseFace base_face(const TrimmedPatch& patch, int loop, int per_piece, const std::string& what) {
  if (loop < 0 || loop >= patch.region.size()) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: no trim loop {} (the face has {})", what, loop, patch.region.size()));
  }
  BaseFace out{.surface = patch.surface, .reversed = patch.reversed, .polygon = {}};
  for (const TrimSegment& s : patch.region.loop(loop).segments()) {
    for (const geom::NurbsCurve2& piece : geom::bezier_segments(s.curve)) {
      for (int k = 0; k < per_piece; ++k) {
        out.polygon.push_back(piece.evaluate(piece.first_param() + (piece.last_param() - piece.first_param()) * k / per_piece));
      }
    }
  }
  if (!out.polygon.empty()) out.polygon.push_back(out.polygon.front());
  out.held = other_loops(patch, loop);
  return out;
}

int winding(const BaseFace& face, double tol) {
  if (face.polygon.size() < 2 || !(face.period_u > 0.0)) return 0;
  const Vec2 d = face.polygon.back() - face.polygon.front();
  for (int k : {1, -1}) {
    if ((d - Vec2(k * face.period_u, 0.0)).norm() <= tol) return k;
  }
  return 0;
}

std::vector<std::vector<geom::NurbsCurve2>> end_paths(const TrimmedPatch& patch, int loop) {
  const geom::NurbsSurface& s = patch.surface;
  if (loop < 0 || loop >= patch.region.size() || !closed_in_u(s, kClosure)) return {};
  // The loop as Bezier pieces: a polyline segment may hold a seam side among its sides.
  std::vector<geom::NurbsCurve2> pieces;
  for (const TrimSegment& seg : patch.region.loop(loop).segments()) {
    for (geom::NurbsCurve2& p : geom::bezier_segments(seg.curve)) pieces.push_back(std::move(p));
  }
  const double tol = 1e-9 * (s.last_u() - s.first_u());
  // A seam side: a piece that runs along u = first_u or u = last_u.
  auto on_seam = [&](const geom::NurbsCurve2& piece) {
    for (double u : {s.first_u(), s.last_u()}) {
      bool along = true;
      for (const Vec2& p : piece.control_points()) along &= std::abs(p.x() - u) <= tol;
      if (along) return true;
    }
    return false;
  };
  std::vector<std::size_t> sides;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (on_seam(pieces[i])) sides.push_back(i);
  }
  if (sides.size() != 2) return {};
  std::vector<std::vector<geom::NurbsCurve2>> ends;
  for (int k = 0; k < 2; ++k) {
    const std::size_t from = sides[static_cast<std::size_t>(k)], to = sides[static_cast<std::size_t>(1 - k)];
    std::vector<geom::NurbsCurve2> end;
    for (std::size_t i = (from + 1) % pieces.size(); i != to; i = (i + 1) % pieces.size()) end.push_back(pieces[i]);
    if (end.empty()) return {};
    ends.push_back(std::move(end));
  }
  return ends;
}

std::vector<BaseFace> ends_around(const TrimmedPatch& patch, int loop, int per_piece) {
  const geom::NurbsSurface& s = patch.surface;
  const double tol = 1e-9 * (s.last_u() - s.first_u());
  std::vector<BaseFace> ends;
  const std::vector<std::vector<geom::NurbsCurve2>> paths = end_paths(patch, loop);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::vector<geom::NurbsCurve2>& path = paths[k];
    BaseFace end{.surface = s, .reversed = patch.reversed, .polygon = {}, .period_u = s.last_u() - s.first_u(),
                 .held = other_loops(patch, loop)};
    const std::vector<geom::NurbsCurve2>& other = paths[1 - k];
    end.held.insert(end.held.end(), other.begin(), other.end());
    for (const geom::NurbsCurve2& piece : path) {
      // per_piece points for every span of the surface the piece runs over (a wall's end is one
      // straight piece along the whole of u).
      const double a = piece.evaluate(piece.first_param()).x(), b = piece.evaluate(piece.last_param()).x();
      int spans = 1;
      for (double knot : s.knots_u()) spans += knot > std::min(a, b) + tol && knot < std::max(a, b) - tol ? 1 : 0;
      const int count = per_piece * spans;
      for (int j = 0; j < count; ++j) {
        end.polygon.push_back(piece.evaluate(piece.first_param() + (piece.last_param() - piece.first_param()) * j / count));
      }
    }
    end.polygon.push_back(path.back().evaluate(path.back().last_param()));
    ends.push_back(std::move(end));
  }
  return ends;
}

std::pair<BaseFace, BaseFace> facing(const std::vector<BaseFace>& a, const std::vector<BaseFace>& b) {
  if (a.empty() || b.empty()) throw Error(ErrorCode::kInvalidArgument, "connection: a face has no loop to connect along");
  auto centroid = [](const BaseFace& f) {
    geom::Vec3 c = geom::Vec3::Zero();
    for (const Vec2& v : f.polygon) c += f.surface.evaluate(v.x(), v.y());
    return geom::Vec3(c / static_cast<double>(f.polygon.size()));
  };
  std::pair<std::size_t, std::size_t> best{0, 0};
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double d = (centroid(a[i]) - centroid(b[j])).norm();
      if (d < nearest) {
        nearest = d;
        best = {i, j};
      }
    }
  }
  return {a[best.first], b[best.second]};
}

void check_polygon(const BaseFace& face, double tol, const std::string& what) {
  const std::vector<Vec2>& p = face.polygon;
  if (p.size() < 4) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: the trimming polygon has {} vertices; at least 3 and the first again at the end", what,
                            p.size()));
  }
  if (!p.back().allFinite()) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: the trimming polygon's closing vertex is not finite", what));
  }
  const int around = winding(face, tol);
  if (around == 0 && (p.back() - p.front()).norm() > tol) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: the trimming polygon is not closed: its last vertex is {:.3g} from its first{}", what,
                            (p.back() - p.front()).norm(),
                            face.period_u > 0.0 ? " and not one period along the closed face either" : ""));
  }
  const std::size_t n = p.size() - 1;
  const geom::NurbsSurface& s = face.surface;
  const bool closed_face = face.period_u > 0.0;
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = p[i];
    const bool outside_u = !closed_face && (v.x() < s.first_u() - tol || v.x() > s.last_u() + tol);
    if (!v.allFinite() || outside_u || v.y() < s.first_v() - tol || v.y() > s.last_v() + tol) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: polygon vertex {} ({}, {}) lies outside the surface's domain",
                                                           what, i, v.x(), v.y()));
    }
    if ((p[i + 1] - v).norm() <= tol) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: polygon vertices {} and {} coincide", what, i, (i + 1) % n));
    }
    area += cross(v, p[i + 1]);
  }
  if (const std::optional<std::pair<std::size_t, std::size_t>> c = first_crossing(p, tol)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: the trimming polygon crosses itself (sides {} and {})", what, c->first, c->second));
  }
  if (around == 0 && std::abs(area) <= tol * tol) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: the trimming polygon encloses no area", what));
  }
}

}  // namespace brep::connect
