#include "geom/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "geom/bezier_patch.hpp"
#include "geom/bounds.hpp"
#include "geom/detail/de_casteljau.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

namespace {

// Whether a step made the squared distance worse beyond rounding. Near a minimum the squared
// distance changes by less than its own rounding, so a plain comparison would stop Newton
// at sqrt(epsilon) instead of letting it converge.
bool worse(double next, double now) {
  constexpr double kRounding = 8.0 * std::numeric_limits<double>::epsilon();
  return next > now * (1.0 + kRounding);
}

// ---- curves -------------------------------------------------------------------------------

// Cosine of the widest angle between legs of the control polygon: near 1 when the piece is
// nearly straight, where the distance to any point has at most one interior minimum.
template <int Dim>
double polygon_straightness(const BezierPolygon<Dim>& piece) {
  using Point = typename NurbsCurve<Dim>::Point;
  std::vector<Point> legs;
  for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
    const Point d = piece.points[i + 1].template head<Dim>() / piece.points[i + 1][Dim] -
                    piece.points[i].template head<Dim>() / piece.points[i][Dim];
    if (d.norm() > 0.0) legs.push_back(d.normalized());
  }
  double worst = 1.0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    for (std::size_t j = i + 1; j < legs.size(); ++j) worst = std::min(worst, legs[i].dot(legs[j]));
  }
  return worst;
}

// Damped, projected Newton on f(u) = C'(u) . (C(u) - p) over the whole domain.
template <int Dim>
CurveProjection<Dim> newton_curve(const NurbsCurve<Dim>& c, const typename NurbsCurve<Dim>::Point& p, double u,
                                  double step_tol, int max_iter) {
  using Point = typename NurbsCurve<Dim>::Point;
  const double lo = c.first_param();
  const double hi = c.last_param();
  Point d[3];
  auto dist2 = [&](double t) { return (c.evaluate(t) - p).squaredNorm(); };
  double f_u = dist2(u);
  for (int iter = 0; iter < max_iter; ++iter) {
    c.derivatives(u, 2, d);
    const Point r = d[0] - p;
    const double g = d[1].dot(r);
    const double h = d[2].dot(r) + d[1].squaredNorm();
    double step = h > 0.0 ? -g / h : (g > 0.0 ? -1.0 : 1.0) * 0.1 * (hi - lo);
    double next = std::clamp(u + step, lo, hi);
    double f_next = dist2(next);
    for (int halve = 0; halve < 40 && worse(f_next, f_u); ++halve) {
      step *= 0.5;
      next = std::clamp(u + step, lo, hi);
      f_next = dist2(next);
    }
    if (worse(f_next, f_u)) break;
    const double moved = std::abs(next - u) * d[1].norm();
    u = next;
    f_u = f_next;
    if (moved <= step_tol) break;
  }
  const Point q = c.evaluate(u);
  return {u, q, (q - p).norm()};
}

// Nearest first, one entry per minimum: Newton runs from neighbouring pieces meet there.
template <class Projection>
std::vector<Projection> distinct_nearest_first(std::vector<Projection> found, double same) {
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.distance < y.distance; });
  std::vector<Projection> out;
  for (const auto& f : found) {
    if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return (o.point - f.point).norm() <= same; })) {
      out.push_back(f);
    }
  }
  return out;
}

// ---- surfaces -----------------------------------------------------------------------------

SurfaceProjection newton_surface(const NurbsSurface& s, const Vec3& p, double u, double v, double step_tol,
                                 int max_iter) {
  const double u_lo = s.first_u(), u_hi = s.last_u();
  const double v_lo = s.first_v(), v_hi = s.last_v();
  auto dist2 = [&](double a, double b) { return (s.evaluate(a, b) - p).squaredNorm(); };
  double f_uv = dist2(u, v);
  for (int iter = 0; iter < max_iter; ++iter) {
    const SurfaceD2 d = s.evaluate_d2(u, v);
    const Vec3 r = d.point - p;
    Eigen::Vector2d g(r.dot(d.du), r.dot(d.dv));
    Eigen::Matrix2d h;
    h << d.du.squaredNorm() + r.dot(d.duu), d.du.dot(d.dv) + r.dot(d.duv), d.du.dot(d.dv) + r.dot(d.duv),
        d.dv.squaredNorm() + r.dot(d.dvv);
    // Coordinates held at a bound whose gradient pushes outward stay there (projected Newton).
    const bool hold_u = (u <= u_lo && g[0] > 0) || (u >= u_hi && g[0] < 0);
    const bool hold_v = (v <= v_lo && g[1] > 0) || (v >= v_hi && g[1] < 0);
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    if (hold_u && hold_v) break;
    if (hold_u) {
      step[1] = h(1, 1) > 0 ? -g[1] / h(1, 1) : -g[1];
    } else if (hold_v) {
      step[0] = h(0, 0) > 0 ? -g[0] / h(0, 0) : -g[0];
    } else if (h.determinant() > 0 && h(0, 0) > 0) {
      step = -h.ldlt().solve(g);
    } else {
      // Not a local quadratic bowl here: go downhill along the gradient instead.
      const double scale = d.du.squaredNorm() + d.dv.squaredNorm();
      step = -g / (scale > 0 ? scale : 1.0);
    }
    double nu = std::clamp(u + step[0], u_lo, u_hi);
    double nv = std::clamp(v + step[1], v_lo, v_hi);
    double f_next = dist2(nu, nv);
    for (int halve = 0; halve < 40 && worse(f_next, f_uv); ++halve) {
      step *= 0.5;
      nu = std::clamp(u + step[0], u_lo, u_hi);
      nv = std::clamp(v + step[1], v_lo, v_hi);
      f_next = dist2(nu, nv);
    }
    if (worse(f_next, f_uv)) break;
    const double moved = ((nu - u) * d.du + (nv - v) * d.dv).norm();
    u = nu;
    v = nv;
    f_uv = f_next;
    if (moved <= step_tol) break;
  }
  const Vec3 q = s.evaluate(u, v);
  return {u, v, q, (q - p).norm()};
}

// The local minima of the distance from p to c, whose Bezier pieces are given, in parameter
// order: pieces farther than the best distance found so far are pruned, those nearly straight
// get Newton from their ends and middle, the others are halved. Pieces farther than `bound` are
// not searched (none found: an empty result), and the search stops at a point nearer than
// `enough`.
template <int Dim>
std::vector<CurveProjection<Dim>> minima_on_pieces(const NurbsCurve<Dim>& c, const std::vector<BezierPolygon<Dim>>& pieces,
                                                   const typename NurbsCurve<Dim>::Point& p, const ProjectionOptions& options,
                                                   double bound = std::numeric_limits<double>::infinity(),
                                                   double enough = 0.0) {
  constexpr double kStraight = 0.7;  // legs within ~45 degrees of each other
  const double size = std::max(control_box(c).diagonal(), std::numeric_limits<double>::min());
  const double step_tol = options.relative_tolerance * size;
  std::vector<CurveProjection<Dim>> found;
  double best = bound;
  std::vector<std::pair<BezierPolygon<Dim>, int>> stack;
  for (const BezierPolygon<Dim>& whole : pieces) {
    if (best < enough) break;
    if (std::sqrt(whole.box().squared_distance(p)) > best + step_tol) continue;
    stack.push_back({whole, 0});
    while (!stack.empty() && !(best < enough)) {
      auto [piece, depth] = std::move(stack.back());
      stack.pop_back();
      const double lower = std::sqrt(piece.box().squared_distance(p));
      if (lower > best + step_tol) continue;
      if (depth < options.max_depth && polygon_straightness(piece) < kStraight) {
        auto [left, right] = piece.halves();
        stack.push_back({std::move(right), depth + 1});
        stack.push_back({std::move(left), depth + 1});
        continue;
      }
      for (double start : {piece.first, 0.5 * (piece.first + piece.last), piece.last}) {
        const auto r = newton_curve(c, p, start, step_tol, options.max_newton_iterations);
        best = std::min(best, r.distance);
        found.push_back(r);
      }
    }
  }
  return distinct_nearest_first(std::move(found), std::max(1e3 * step_tol, 1e-9 * size));
}

}  // namespace

template <int Dim>
CurveProjector<Dim>::CurveProjector(const NurbsCurve<Dim>& c, const ProjectionOptions& options)
    : curve_(c), options_(options), pieces_(bezier_polygons(c)) {}

template <int Dim>
std::vector<CurveProjection<Dim>> CurveProjector<Dim>::local_minima(const Point& p) const {
  return minima_on_pieces(curve_, pieces_, p, options_);
}

template <int Dim>
bool CurveProjector<Dim>::within(const Point& p, double radius) const {
  const std::vector<CurveProjection<Dim>> near = minima_on_pieces(curve_, pieces_, p, options_, radius, radius);
  return !near.empty() && near.front().distance < radius;
}

template <int Dim>
std::vector<CurveProjection<Dim>> local_minima(const NurbsCurve<Dim>& c, const typename NurbsCurve<Dim>::Point& p,
                                               const ProjectionOptions& options) {
  return minima_on_pieces(c, bezier_polygons(c), p, options);
}

template <int Dim>
CurveProjection<Dim> closest_point(const NurbsCurve<Dim>& c, const typename NurbsCurve<Dim>::Point& p,
                                   const ProjectionOptions& options) {
  return local_minima(c, p, options).front();
}

std::vector<SurfaceProjection> local_minima(const NurbsSurface& s, const Vec3& p, const ProjectionOptions& options) {
  const double size = std::max(control_box(s).diagonal(), std::numeric_limits<double>::min());
  const double step_tol = options.relative_tolerance * size;
  // A piece is a leaf once it strays from its corners' bilinear patch by a small fraction of
  // its size: then the distance has one basin there.
  constexpr double kFlat = 0.05;
  std::vector<SurfaceProjection> found;
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::pair<BezierPatch, int>> stack;
  for (auto& patch : bezier_patches(s)) stack.push_back({std::move(patch), 0});
  std::reverse(stack.begin(), stack.end());
  while (!stack.empty()) {
    auto [patch, depth] = std::move(stack.back());
    stack.pop_back();
    const Box3 box = patch.control_box();
    if (std::sqrt(box.squared_distance(p)) > best + step_tol) continue;
    if (depth < options.max_depth && patch.flatness() > kFlat * box.diagonal()) {
      // Halve along the direction in which the patch is longer in space.
      const Vec3 along_u = patch.control_point(patch.degree_u(), 0) - patch.control_point(0, 0) +
                           patch.control_point(patch.degree_u(), patch.degree_v()) -
                           patch.control_point(0, patch.degree_v());
      const Vec3 along_v = patch.control_point(0, patch.degree_v()) - patch.control_point(0, 0) +
                           patch.control_point(patch.degree_u(), patch.degree_v()) -
                           patch.control_point(patch.degree_u(), 0);
      const Direction d = (depth % 2 == 0) == (along_u.norm() >= along_v.norm()) ? Direction::kU : Direction::kV;
      const double mid = d == Direction::kU ? 0.5 * (patch.u0() + patch.u1()) : 0.5 * (patch.v0() + patch.v1());
      auto halves = patch.split(d, mid);
      stack.push_back({std::move(halves.second), depth + 1});
      stack.push_back({std::move(halves.first), depth + 1});
      continue;
    }
    const auto r = newton_surface(s, p, 0.5 * (patch.u0() + patch.u1()), 0.5 * (patch.v0() + patch.v1()), step_tol,
                                  options.max_newton_iterations);
    best = std::min(best, r.distance);
    found.push_back(r);
  }
  return distinct_nearest_first(std::move(found), std::max(1e3 * step_tol, 1e-9 * size));
}

SurfaceProjection closest_point(const NurbsSurface& s, const Vec3& p, const ProjectionOptions& options) {
  return local_minima(s, p, options).front();
}

template class CurveProjector<2>;
template class CurveProjector<3>;
template std::vector<CurveProjection<2>> local_minima(const NurbsCurve<2>&, const NurbsCurve<2>::Point&,
                                                      const ProjectionOptions&);
template std::vector<CurveProjection<3>> local_minima(const NurbsCurve<3>&, const NurbsCurve<3>::Point&,
                                                      const ProjectionOptions&);
template CurveProjection<2> closest_point(const NurbsCurve<2>&, const NurbsCurve<2>::Point&, const ProjectionOptions&);
template CurveProjection<3> closest_point(const NurbsCurve<3>&, const NurbsCurve<3>::Point&, const ProjectionOptions&);

}  // namespace brep::geom
