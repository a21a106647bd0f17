#include "brep/trim_loop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geom/adaptive_quadrature.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/detail/binomial.hpp"
#include "geom/knot_vector.hpp"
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

namespace {

// The coefficients of polynomial_piece_area for degree p: C(p,i) C(p-1,k) / C(2p-1,i+k),
// k < p, in rows of kMaxDegree. Computed once for every degree: in the double loop they were
// most of its cost.
struct AreaCoefficients {
  std::array<std::array<double, (geom::kMaxDegree + 1) * geom::kMaxDegree>, geom::kMaxDegree + 1> of_degree{};
  AreaCoefficients() {
    for (int p = 1; p <= geom::kMaxDegree; ++p) {
      for (int i = 0; i <= p; ++i) {
        for (int k = 0; k < p; ++k) {
          of_degree[static_cast<std::size_t>(p)][static_cast<std::size_t>(i * geom::kMaxDegree + k)] =
              geom::detail::binomial(p, i) * geom::detail::binomial(p - 1, k) / geom::detail::binomial(2 * p - 1, i + k);
        }
      }
    }
  }
};

// 1/2 of the integral of u v' - v u' along a polynomial Bezier piece, in closed form: with
// C' = p sum_k dP_k B_k^(p-1) and the integral of B_i^p B_k^(p-1) over [0, 1] equal to
// C(p, i) C(p-1, k) / (2p C(2p-1, i+k)), it is 1/4 sum_ik P_i x dP_k C(p,i) C(p-1,k) / C(2p-1,i+k).
double polynomial_piece_area(const geom::BezierPolygon2& piece) {
  static const AreaCoefficients coefficients;
  const int p = piece.degree();
  const auto& c = coefficients.of_degree[static_cast<std::size_t>(p)];
  double sum = 0.0;
  for (int i = 0; i <= p; ++i) {
    const Vec2 pi = piece.points[static_cast<std::size_t>(i)].head<2>();
    for (int k = 0; k < p; ++k) {
      const Vec2 dk = piece.points[static_cast<std::size_t>(k + 1)].head<2>() - piece.points[static_cast<std::size_t>(k)].head<2>();
      sum += (pi.x() * dk.y() - pi.y() * dk.x()) * c[static_cast<std::size_t>(i * geom::kMaxDegree + k)];
    }
  }
  return 0.25 * sum;
}

// The area between a conic arc and its chord as a fraction of its control triangle's, for
// the arc's weight w in standard form (end weights 1): affine maps keep the ratio, so the
// unit circle's arc of half-angle acos(w) gives it, w (t - w s) / s^3 with s = sin t (and the
// hyperbola's, w (w s - acosh w) / s^3 with s = sqrt(w^2 - 1), for w > 1). Near w = 1 (the
// parabola's 2/3) both cancel: the series in e = 1 - w^2 there, a_k+1 = a_k (2k+2)/(2k+5).
double conic_segment_fraction(double w) {
  const double e = 1.0 - w * w;
  constexpr double kSeriesRange = 0.05;  // 14 terms reach rounding; cancellation costs 1/e
  if (std::abs(e) < kSeriesRange) {
    double a = -2.0 / 15.0, power = e, sum = 2.0 / 3.0 + a * e;
    for (int k = 1; k < 14; ++k) {
      a *= (2.0 * k + 2.0) / (2.0 * k + 5.0);
      power *= e;
      sum += a * power;
    }
    return sum;
  }
  if (e > 0.0) {
    const double s = std::sqrt(e);
    return w * (std::acos(w) - w * s) / (s * s * s);
  }
  const double s = std::sqrt(-e);
  return w * (w * s - std::acosh(w)) / (s * s * s);
}

// 1/2 of the integral of u v' - v u' along a rational quadratic Bezier piece (a conic arc), in
// closed form: the triangle from the origin to its chord plus the segment between chord and arc.
double conic_piece_area(const geom::BezierPolygon2& piece) {
  const Vec3 &h0 = piece.points[0], &h1 = piece.points[1], &h2 = piece.points[2];
  const Vec2 p0 = h0.head<2>() / h0.z(), p1 = h1.head<2>() / h1.z(), p2 = h2.head<2>() / h2.z();
  const auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double w = h1.z() / std::sqrt(h0.z() * h2.z());
  return 0.5 * cross(p0, p2) + conic_segment_fraction(w) * 0.5 * cross(p1 - p0, p2 - p0);
}

// The same for a rational curve, adaptively span by span (the integrand is smooth within one).
double rational_curve_area(const geom::NurbsCurve2& c) {
  Vec2 d[2];
  const auto integrand = [&](double t) {
    c.derivatives(t, 1, d);
    return 0.5 * (d[0].x() * d[1].y() - d[0].y() * d[1].x());
  };
  const std::vector<double>& knots = c.knots();
  const std::size_t p = static_cast<std::size_t>(c.degree()), n = static_cast<std::size_t>(c.size());
  double area = 0.0;
  for (std::size_t k = p; k < n; ++k) {
    if (knots[k + 1] > knots[k]) area += geom::integrate(integrand, knots[k], knots[k + 1]);
  }
  return area;
}

// `c` moved by -origin, its homogeneous points moved before any subdivision rounds them.
geom::NurbsCurve2 moved_back(const geom::NurbsCurve2& c, const Vec2& origin) {
  std::vector<Vec3> points = c.homogeneous_points();
  for (Vec3& h : points) h.head<2>() -= h.z() * origin;
  return geom::NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(points));
}

}  // namespace

double TrimLoop::signed_area() const {
  // A = 1/2 (u dv - v du) along the loop (Green's theorem), about a point of the loop: about
  // the domain's origin, a small loop far from it would be the difference of large terms.
  if (segments_.empty()) return 0.0;
  const Vec2 origin = segments_.front().start();
  double area = 0.0;
  for (const TrimSegment& s : segments_) {
    const geom::NurbsCurve2 curve = moved_back(s.curve, origin);
    if (curve.is_rational() && curve.degree() != 2) {
      area += rational_curve_area(curve);
      continue;
    }
    for (const geom::BezierPolygon2& piece : geom::bezier_polygons(curve)) {
      area += curve.is_rational() ? conic_piece_area(piece) : polynomial_piece_area(piece);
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
