#include "geom/curve_on_surface.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

NurbsCurve3 isoparametric_curve(const NurbsSurface& s, Direction fixed, double t) {
  const bool fix_u = fixed == Direction::kU;
  const auto& knots = s.knots(fixed);
  const int p = s.degree(fixed);
  const int span = find_span(knots, p, t);
  double basis[kMaxDegree + 1];
  basis_functions(knots, span, p, t, basis);
  const int count = fix_u ? s.count_v() : s.count_u();
  std::vector<Vec4> points(static_cast<std::size_t>(count), Vec4::Zero());
  for (int a = 0; a < count; ++a) {
    for (int j = 0; j <= p; ++j) {
      const int b = span - p + j;
      points[static_cast<std::size_t>(a)] += basis[j] * (fix_u ? s.homogeneous_point(b, a) : s.homogeneous_point(a, b));
    }
  }
  const Direction along = fix_u ? Direction::kV : Direction::kU;
  return NurbsCurve3::from_homogeneous(s.degree(along), s.knots(along), std::move(points));
}

bool is_affine(const NurbsSurface& s, double tolerance) {
  if (s.degree_u() != 1 || s.degree_v() != 1 || s.count_u() != 2 || s.count_v() != 2 || s.is_rational()) return false;
  const Vec3 d = s.control_point(1, 1) - s.control_point(1, 0) - s.control_point(0, 1) + s.control_point(0, 0);
  return d.norm() <= tolerance;
}

namespace {

// The part of an iso-line curve between two parameters of its own, oriented from a to b.
NurbsCurve3 piece(const NurbsCurve3& line, double a, double b) {
  const double lo = std::min(a, b);
  const double hi = std::max(a, b);
  NurbsCurve3 c = line;
  if (lo > c.first_param()) c = split(c, lo).second;
  if (hi < c.last_param()) c = split(c, hi).first;
  return a <= b ? c : reversed(c);
}

}  // namespace

std::optional<NurbsCurve3> exact_image(const NurbsSurface& s, const NurbsCurve2& c) {
  if (is_affine(s, 0.0)) {
    // S(u, v) = P00 + a (u - u0) + b (v - v0), applied to each homogeneous control point.
    const Vec3 p00 = s.control_point(0, 0);
    const Vec3 a = (s.control_point(1, 0) - p00) / (s.last_u() - s.first_u());
    const Vec3 b = (s.control_point(0, 1) - p00) / (s.last_v() - s.first_v());
    std::vector<Vec4> points;
    for (const auto& h : c.homogeneous_points()) {
      const double w = h[2];
      const Vec3 q = p00 + a * (h[0] / w - s.first_u()) + b * (h[1] / w - s.first_v());
      points.emplace_back(w * q.x(), w * q.y(), w * q.z(), w);
    }
    return NurbsCurve3::from_homogeneous(c.degree(), c.knots(), std::move(points));
  }
  if (c.degree() != 1 || c.size() != 2) return std::nullopt;
  const Vec2 p = c.control_point(0);
  const Vec2 q = c.control_point(1);
  if (p == q) return std::nullopt;
  const bool fix_u = p.x() == q.x();
  const bool fix_v = p.y() == q.y();
  if (!fix_u && !fix_v) return std::nullopt;
  const NurbsCurve3 line = isoparametric_curve(s, fix_u ? Direction::kU : Direction::kV, fix_u ? p.x() : p.y());
  const double a = fix_u ? p.y() : p.x();
  const double b = fix_u ? q.y() : q.x();
  // The iso-line runs over the surface parameter; map it affinely onto c's domain.
  NurbsCurve3 image = piece(line, a, b);
  return reparametrized(image, c.first_param(), c.last_param());
}

std::optional<NurbsCurve2> affine_preimage(const NurbsSurface& s, const NurbsCurve3& c) {
  if (!is_affine(s, 0.0)) return std::nullopt;
  const Vec3 p00 = s.control_point(0, 0);
  const Vec3 a = (s.control_point(1, 0) - p00) / (s.last_u() - s.first_u());
  const Vec3 b = (s.control_point(0, 1) - p00) / (s.last_v() - s.first_v());
  return affine_preimage(p00, a, b, Vec2(s.first_u(), s.first_v()), c);
}

std::optional<NurbsCurve2> affine_preimage(const Vec3& origin, const Vec3& a, const Vec3& b, const Vec2& uv0,
                                           const NurbsCurve3& c) {
  // The normal equations of q = origin + a (u - u0) + b (v - v0), solved by Cramer's rule.
  const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
  const double det = aa * bb - ab * ab;
  if (!(det > 0.0)) return std::nullopt;
  std::vector<Vec3> points;
  for (const Vec4& h : c.homogeneous_points()) {
    const double w = h[3];
    const Vec3 d = h.head<3>() / w - origin;
    const double u = uv0.x() + (bb * a.dot(d) - ab * b.dot(d)) / det;
    const double v = uv0.y() + (aa * b.dot(d) - ab * a.dot(d)) / det;
    points.emplace_back(w * u, w * v, w);
  }
  return NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(points));
}

}  // namespace brep::geom
