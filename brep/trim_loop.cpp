#include "brep/trim_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geom/adaptive_quadrature.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"

namespace brep {

using geom::Vec2;
using geom::Vec3;

TrimLoop::TrimLoop(std::vector<TrimSegment> segments) : segments_(std::move(segments)) {}

double TrimLoop::closure_gap() const {
  double worst = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const auto& next = segments_[(i + 1) % segments_.size()];
    worst = std::max(worst, (segments_[i].end() - next.start()).norm());
  }
  return worst;
}

double TrimLoop::signed_area() const {
  // A = 1/2 (u dv - v du) along the loop, integrated knot span by knot span (the integrand is
  // smooth within a span) on the curves themselves: no Bezier extraction.
  double area = 0.0;
  for (const TrimSegment& s : segments_) {
    const geom::NurbsCurve2& c = s.curve;
    Vec2 d[2];
    auto integrand = [&](double t) {
      c.derivatives(t, 1, d);
      return 0.5 * (d[0].x() * d[1].y() - d[0].y() * d[1].x());
    };
    const bool exact = !c.is_rational() && c.degree() <= 16;
    // u v' - v u' of a polynomial span has degree 2p - 1: p Gauss points are exact.
    const geom::QuadratureRule rule = geom::gauss_legendre(std::max(1, exact ? c.degree() : 1));
    const std::vector<double>& knots = c.knots();
    for (std::size_t k = static_cast<std::size_t>(c.degree()); k + 1 < knots.size() - static_cast<std::size_t>(c.degree()); ++k) {
      const double a = knots[k], len = knots[k + 1] - a;
      if (!(len > 0.0)) continue;
      if (!exact) {
        area += geom::integrate(integrand, a, knots[k + 1]);
        continue;
      }
      for (std::size_t q = 0; q < rule.nodes.size(); ++q) area += rule.weights[q] * len * integrand(a + len * rule.nodes[q]);
    }
  }
  return area;
}

TrimLoop TrimLoop::reversed() const {
  std::vector<TrimSegment> out;
  for (auto it = segments_.rbegin(); it != segments_.rend(); ++it) out.push_back({geom::reversed(it->curve), it->edge});
  return TrimLoop(std::move(out));
}

geom::Box2 TrimLoop::bounds() const {
  geom::Box2 box;
  for (const TrimSegment& s : segments_) box.extend(geom::control_box(s.curve));
  return box;
}

namespace {

// The signed crossing of the ray from p towards +x by the segment a -> b (Sunday's rule: the
// winding number of a closed polygon is the sum over its edges, with no trigonometry).
int ray_crossing(const Vec2& a, const Vec2& b, const Vec2& p) {
  const double left = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
  if (a.y() <= p.y()) return b.y() > p.y() && left > 0.0 ? 1 : 0;
  return b.y() <= p.y() && left < 0.0 ? -1 : 0;
}

// The polygon of chords, walked one vertex at a time and closed back to its first vertex.
struct ChordWalk {
  explicit ChordWalk(const Vec2& point) : p(point) {}
  const Vec2& p;
  bool started = false;
  Vec2 first = Vec2::Zero(), last = Vec2::Zero();
  int winding = 0;
  void to(const Vec2& q) {
    if (started) {
      winding += ray_crossing(last, q, p);
    } else {
      first = q;
      started = true;
    }
    last = q;
  }
  int closed() const { return started ? winding + ray_crossing(last, first, p) : 0; }
};

// Walks the piece's chords past p; false when p is within tol of it.
bool sweep(const geom::BezierPolygon2& piece, const Vec2& p, double tol, int depth, ChordWalk& walk) {
  if (!piece.box().contains(p, tol)) {
    walk.to(piece.start());
    walk.to(piece.end());
    return true;
  }
  constexpr int kMaxDepth = 60;  // halvings: far below any tolerance of a double-precision domain
  if (piece.box().diagonal() <= tol || depth >= kMaxDepth) return false;
  const auto [left, right] = piece.halves();
  return sweep(left, p, tol, depth + 1, walk) && sweep(right, p, tol, depth + 1, walk);
}

}  // namespace

std::optional<int> TrimLoop::winding_number(const Vec2& p, double tol) const {
  // Outside the box of the control points the loop cannot wind around p.
  if (!bounds().contains(p, tol)) return 0;
  return winding_number(bezier_pieces(), p, tol);
}

std::vector<geom::BezierPolygon2> TrimLoop::bezier_pieces() const {
  std::vector<geom::BezierPolygon2> out;
  for (const TrimSegment& s : segments_) {
    for (auto& bez : geom::bezier_polygons(s.curve)) out.push_back(std::move(bez));
  }
  return out;
}

std::optional<int> TrimLoop::winding_number(std::span<const geom::BezierPolygon2> pieces, const Vec2& p, double tol) {
  // A loop whose ends do not quite meet is closed by the chords across its gaps.
  ChordWalk walk(p);
  for (const geom::BezierPolygon2& bez : pieces) {
    if (!sweep(bez, p, tol, 0, walk)) return std::nullopt;
  }
  return walk.closed();
}

double TrimLoop::distance(const Vec2& p) const {
  double best = INFINITY;
  for (const TrimSegment& s : segments_) {
    if (std::sqrt(geom::control_box(s.curve).squared_distance(p)) >= best) continue;
    best = std::min(best, geom::closest_point(s.curve, p).distance);
  }
  return best;
}

std::vector<Vec2> TrimLoop::sample_points(int per_piece) const {
  std::vector<Vec2> out;
  for (const geom::BezierPolygon2& bez : bezier_pieces()) {
    for (int i = 0; i < per_piece; ++i) out.push_back(bez.evaluate(bez.first + (bez.last - bez.first) * (i + 0.5) / per_piece));
  }
  return out;
}

}  // namespace brep
