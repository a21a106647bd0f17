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
  // A = 1/2 (u dv - v du) along the loop, integrated piece by piece.
  double area = 0.0;
  for (const TrimSegment& s : segments_) {
    for (const auto& piece : geom::bezier_segments(s.curve)) {
      Vec2 d[2];
      if (!piece.is_rational() && piece.degree() <= 16) {
        // u v' - v u' of a polynomial piece has degree 2p - 1: p Gauss points are exact.
        const geom::QuadratureRule rule = geom::gauss_legendre(std::max(1, piece.degree()));
        const double a = piece.first_param(), len = piece.last_param() - a;
        for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
          piece.derivatives(a + len * rule.nodes[k], 1, d);
          area += rule.weights[k] * len * 0.5 * (d[0].x() * d[1].y() - d[0].y() * d[1].x());
        }
        continue;
      }
      area += geom::integrate(
          [&](double t) {
            piece.derivatives(t, 1, d);
            return 0.5 * (d[0].x() * d[1].y() - d[0].y() * d[1].x());
          },
          piece.first_param(), piece.last_param());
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

// Signed angle from a to b in (-pi, pi].
double angle_between(const Vec2& a, const Vec2& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

// Adds the angle the Bezier piece sweeps around p; false when p is within tol of it.
bool sweep(const geom::NurbsCurve2& piece, const Vec2& p, double tol, int depth, double& angle) {
  const geom::Box2 box = geom::control_box(piece);
  if (!box.contains(p, tol)) {
    // The piece lies in a convex set clear of p: it sweeps less than a half turn.
    angle += angle_between(piece.evaluate(piece.first_param()) - p, piece.evaluate(piece.last_param()) - p);
    return true;
  }
  constexpr int kMaxDepth = 60;  // halvings: far below any tolerance of a double-precision domain
  if (box.diagonal() <= tol || depth >= kMaxDepth) return false;
  const auto [left, right] = geom::split(piece, 0.5 * (piece.first_param() + piece.last_param()));
  return sweep(left, p, tol, depth + 1, angle) && sweep(right, p, tol, depth + 1, angle);
}

}  // namespace

std::optional<int> TrimLoop::winding_number(const Vec2& p, double tol) const {
  // Outside the box of the control points the loop cannot wind around p.
  if (!bounds().contains(p, tol)) return 0;
  return winding_number(bezier_pieces(), p, tol);
}

std::vector<geom::NurbsCurve2> TrimLoop::bezier_pieces() const {
  std::vector<geom::NurbsCurve2> out;
  for (const TrimSegment& s : segments_) {
    for (auto& bez : geom::bezier_segments(s.curve)) out.push_back(std::move(bez));
  }
  return out;
}

std::optional<int> TrimLoop::winding_number(std::span<const geom::NurbsCurve2> pieces, const Vec2& p, double tol) {
  double angle = 0.0;
  for (const geom::NurbsCurve2& bez : pieces) {
    if (!sweep(bez, p, tol, 0, angle)) return std::nullopt;
  }
  // A loop whose ends do not quite meet still winds a whole number of times up to its gap.
  return static_cast<int>(std::lround(angle / (2.0 * std::numbers::pi)));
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
  for (const TrimSegment& s : segments_) {
    for (const auto& bez : geom::bezier_segments(s.curve)) {
      for (int i = 0; i < per_piece; ++i) {
        const double t = bez.first_param() + (bez.last_param() - bez.first_param()) * (i + 0.5) / per_piece;
        out.push_back(bez.evaluate(t));
      }
    }
  }
  return out;
}

}  // namespace brep
