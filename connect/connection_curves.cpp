#include "connect/connection_curves.hpp"

#include <cmath>
#include <functional>
#include <optional>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/parallel_tasks.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/interpolation.hpp"
#include "geom/segment_distance.hpp"

namespace brep::connect {

namespace {

using geom::NurbsCurve2;
using geom::NurbsCurve3;
using geom::Vec2;
using geom::Vec3;

// How close a polygon's last vertex must come to its first (or to its first one period along).
constexpr double kPolygonTolerance = 1e-12;

[[noreturn]] void fail(const std::string& message) { throw Error(ErrorCode::kInvalidArgument, message); }

// The first curves through a face's polygon (in the given order), before alignment.
struct FirstCurves {
  std::vector<Vec2> vertices;  // V_0 .. V_(l-1)
  std::vector<Vec3> images;    // S(V_i)
  NurbsCurve3 curve;
  NurbsCurve2 domain_curve;
  Vec2 drift = Vec2::Zero();   // domain_curve's end minus its start: a period on a loop around a closed face
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // not yet unit or turned
};

// Columns x y z u v interpolated at `params` (closed), as a 3D curve and its domain curve. A
// domain curve that ends `drift` from its start (once around a closed face) is the closed
// interpolant of the points less the drift, linear in the parameter, plus that linear part,
// which a clamped cubic holds exactly (control points at the Greville abscissae).
std::pair<NurbsCurve3, NurbsCurve2> curve_pair(const std::vector<Vec3>& xyz, const std::vector<Vec2>& uv,
                                               const std::vector<double>& params, const Vec2& drift = Vec2::Zero()) {
  const double t0 = params.front(), span = params.back() - params.front();
  auto linear = [&](double t) -> Vec2 { return drift * ((t - t0) / span); };
  Eigen::MatrixXd values(static_cast<Eigen::Index>(xyz.size()), 5);
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const Vec2 d = uv[i] - linear(params[i]);
    values.row(static_cast<Eigen::Index>(i)) << xyz[i].x(), xyz[i].y(), xyz[i].z(), d.x(), d.y();
  }
  const geom::InterpolatedColumns c = geom::interpolate_cubic_columns(values, true, params);
  NurbsCurve2 domain = geom::curve_of_columns<2>(c, 3);
  if (drift != Vec2::Zero()) {
    std::vector<Vec2> points = domain.control_points();
    const std::vector<double>& k = domain.knots();
    const int p = domain.degree();
    for (std::size_t i = 0; i < points.size(); ++i) {
      double greville = 0.0;
      for (int j = 1; j <= p; ++j) greville += k[i + static_cast<std::size_t>(j)];
      points[i] += linear(greville / p);
    }
    domain = NurbsCurve2(p, k, std::move(points));
  }
  return {geom::curve_of_columns<3>(c, 0), std::move(domain)};
}

FirstCurves first_curves(const BaseFace& face, bool reverse) {
  FirstCurves f{.vertices = {face.polygon.begin(), face.polygon.end() - 1},
                .images = {},
                .curve = NurbsCurve3(1, {0, 0, 1, 1}, {Vec3::Zero(), Vec3::UnitX()}),
                .domain_curve = NurbsCurve2(1, {0, 0, 1, 1}, {Vec2::Zero(), Vec2::UnitX()})};
  // Reversed, V_l-1, ..., V_0 closes at V_l-1 - drift.
  f.drift = Vec2(winding(face, kPolygonTolerance) * face.period_u, 0.0);
  if (reverse) {
    std::reverse(f.vertices.begin(), f.vertices.end());
    f.drift = -f.drift;
  }
  for (const Vec2& v : f.vertices) {
    f.images.push_back(face.surface.evaluate(v.x(), v.y()));
    const Vec3 n = face.surface.normal(v.x(), v.y());
    f.normal += face.reversed ? Vec3(-n) : n;
    f.centroid += f.images.back();
  }
  f.centroid /= static_cast<double>(f.images.size());
  f.normal /= static_cast<double>(f.images.size());
  const std::vector<double> params = geom::centripetal_parameters<3>(f.images, true);
  std::tie(f.curve, f.domain_curve) = curve_pair(f.images, f.vertices, params, f.drift);
  return f;
}

// Below this length of the mean of the unit normals along a loop, they mostly cancel (a loop
// around a cylinder: all of them radial) and say nothing about where the face looks.
constexpr double kWeakMeanNormal = 0.25;

// N_ctd (eq. 5), not yet unit or turned; where the normals cancel, the normal of the loop's
// best-fitting plane instead (the least principal axis of its images): along the axis of a
// cylinder whose end the loop runs around.
Vec3 mean_normal(const FirstCurves& f) {
  if (f.normal.norm() >= kWeakMeanNormal) return f.normal;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : f.images) covariance += (p - f.centroid) * (p - f.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(covariance);
  if (e.info() != Eigen::Success || e.eigenvalues()(1) <= 1e-12 * e.eigenvalues()(2)) return f.normal;  // a line
  return e.eigenvectors().col(0);
}

// How the polygon's images turn about `axis` (positive counter-clockwise seen from its tip).
double turning(const FirstCurves& f, const Vec3& axis) {
  double t = 0.0;
  const std::size_t n = f.images.size();
  for (std::size_t i = 0; i < n; ++i) {
    t += (f.images[i] - f.centroid).cross(f.images[(i + 1) % n] - f.images[i]).dot(axis);
  }
  return t;
}

// Parameters where the (polynomial) curve crosses the plane through `at` with normal `n`.
std::vector<double> plane_crossings(const NurbsCurve3& c, const Vec3& at, const Vec3& n) {
  std::vector<Vec2> signed_distance;
  for (int i = 0; i < c.size(); ++i) signed_distance.emplace_back(n.dot(c.control_point(i) - at), 0.0);
  const NurbsCurve2 f(c.degree(), c.knots(), signed_distance);
  const double span = c.last_param() - c.first_param();
  std::vector<double> t = geom::coordinate_crossings(f, 0, 0.0, 1e-12 * span);
  // A closed curve crosses where it closes at most once.
  if (t.size() >= 2 && t.back() - t.front() >= span * (1 - 1e-12)) t.pop_back();
  // Where it closes on the plane, its two ends may lie a rounding error to either side of it
  // (+4e-17 and -3e-17), and the crossing falls between the ends.
  double reach = 0.0;
  for (const Vec2& d : signed_distance) reach = std::max(reach, std::abs(d.x()));
  const bool closes_on_plane = std::abs(signed_distance.front().x()) <= 1e-12 * reach;
  const bool found = !t.empty() && (t.front() - c.first_param() <= 1e-12 * span || c.last_param() - t.back() <= 1e-12 * span);
  if (closes_on_plane && !found) t.insert(t.begin(), c.first_param());
  return t;
}

// The two crossings farthest apart.
std::pair<double, double> outermost(const NurbsCurve3& c, const std::vector<double>& t) {
  std::pair<double, double> best{t[0], t[1]};
  double far = -1.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      const double d = (c.evaluate(t[i]) - c.evaluate(t[j])).norm();
      if (d > far) {
        far = d;
        best = {t[i], t[j]};
      }
    }
  }
  return best;
}

// The closed curve at any parameter, wrapped into its period.
Vec3 wrapped(const NurbsCurve3& c, double t) {
  const double f = c.first_param(), period = c.last_param() - c.first_param();
  double s = std::fmod(t - f, period);
  if (s < 0) s += period;
  return c.evaluate(f + s);
}

// Whether [s, e] of c is short and flat enough: chord below eps/2, arc within eps/2 of it.
bool fine(const NurbsCurve3& c, double s, double e, double eps) {
  const Vec3 a = wrapped(c, s), b = wrapped(c, e);
  if ((b - a).norm() >= 0.5 * eps) return false;
  for (int k = 1; k < 8; ++k) {
    if (geom::distance_to_segment(wrapped(c, s + (e - s) * k / 8), a, b) >= 0.5 * eps) return false;
  }
  return true;
}

// The aligned points of a loop around a closed face moved by whole periods so that they start
// in the face's first period: on the unrolled face (two periods) the whole loop then lies in
// the domain, unless it winds back across the seam by more than the second period allows.
void into_unrolled_domain(std::vector<Vec2>& uv, const BaseFace& face, int k) {
  double lo = uv.front().x(), hi = lo;
  for (const Vec2& p : uv) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  const double shift = -face.period_u * std::floor((lo - face.surface.first_u()) / face.period_u);
  for (Vec2& p : uv) p.x() += shift;
  if (hi + shift > face.surface.last_u()) {
    fail(fmt::format("connection: face {}'s loop runs {:.4g} periods along the closed face; at most two fit", k,
                     (hi - lo) / face.period_u));
  }
}

}  // namespace

ConnectionCurves connection_curves(const BaseFace& a, const BaseFace& b, const CurveOptions& options) {
  for (const BaseFace* f : {&a, &b}) {
    if (f->period_u > 0.0 && f->surface.last_u() - f->surface.first_u() < 1.5 * f->period_u) {
      fail("connection curves: a face closed in u must come unrolled (unrolled_face)");
    }
  }
  check_polygon(a, kPolygonTolerance, "face 0");
  check_polygon(b, kPolygonTolerance, "face 1");
  if (!(options.eps > 0.0) || !std::isfinite(options.eps)) fail(fmt::format("connection: eps {} must be positive", options.eps));
  // The two faces' curves are independent: each on its own thread.
  std::optional<FirstCurves> first0, first1;
  run_in_parallel([&] { first0.emplace(first_curves(a, false)); }, [&] { first1.emplace(first_curves(b, false)); });
  FirstCurves f0 = std::move(*first0), f1 = std::move(*first1);
  const Vec3 axis = f1.centroid - f0.centroid;
  const double gap = axis.norm();
  const double size = std::max(gap, (f0.curve.evaluate(f0.curve.first_param()) - f0.centroid).norm());
  if (gap <= 1e-9 * size) fail("connection: the faces cannot be connected: the two loops' centroids coincide");
  bool reversed1 = false;
  if (turning(f0, axis) * turning(f1, axis) < 0.0) {
    f1 = first_curves(b, true);
    reversed1 = true;
  }
  Vec3 n0 = mean_normal(f0), n1 = mean_normal(f1);
  if (n0.norm() <= 1e-9 || n1.norm() <= 1e-9) {
    fail(fmt::format("connection: the faces cannot be connected: the mean normal along face {}'s loop vanishes",
                     n0.norm() <= 1e-9 ? 0 : 1));
  }
  n0.normalize();
  n1.normalize();
  if (n0.dot(axis) < 0) n0 = -n0;
  if (n1.dot(axis) > 0) n1 = -n1;

  const NurbsCurve3 centroid_line(3, {0, 0, 0, 0, 1, 1, 1, 1},
                                  {f0.centroid, f0.centroid + gap / 3 * n0, f1.centroid + gap / 3 * n1, f1.centroid});
  // The end planes: osculating where the centroid line bends, else one plane through it.
  const Vec3 across = (f0.images.front() - f0.centroid) - (f0.images.front() - f0.centroid).dot(axis) / (gap * gap) * axis;
  auto end_plane = [&](double t) {
    const Vec3 d1 = centroid_line.derivative(t, 1), d2 = centroid_line.derivative(t, 2);
    const Vec3 n = d1.cross(d2);
    return n.norm() > 1e-6 * d1.norm() * d2.norm() && n.norm() > 0 ? Vec3(n.normalized()) : Vec3(d1.cross(across).normalized());
  };
  const std::vector<double> c0 = plane_crossings(f0.curve, f0.centroid, end_plane(0.0));
  const std::vector<double> c1 = plane_crossings(f1.curve, f1.centroid, end_plane(1.0));
  if (c0.size() < 2 || c1.size() < 2) {
    fail(fmt::format("connection: the faces cannot be connected: the centroid line's end plane meets face {}'s "
                     "connection curve fewer than twice",
                     c0.size() < 2 ? 0 : 1));
  }
  auto [a0, b0] = outermost(f0.curve, c0);
  auto [a1, b1] = outermost(f1.curve, c1);
  if ((f0.curve.evaluate(a0) - f0.centroid).dot(f1.curve.evaluate(a1) - f1.centroid) <
      (f0.curve.evaluate(a0) - f0.centroid).dot(f1.curve.evaluate(b1) - f1.centroid)) {
    std::swap(a1, b1);
  }
  const double period0 = f0.curve.last_param() - f0.curve.first_param();
  const double period1 = f1.curve.last_param() - f1.curve.first_param();
  if (b0 < a0) b0 += period0;
  if (b1 < a1) b1 += period1;

  // Concurrent subdivision: a failing piece on either curve splits both. The two halves of the
  // loops (between the end planes' crossings) are independent: each on its own thread, each
  // bounded by max_points, the whole checked after.
  struct AlignedParameters {
    std::vector<double> t0, t1;
  };
  auto too_many = [&] {
    fail(fmt::format("connection: eps {} needs more than {} points per connection curve", options.eps, options.max_points));
  };
  auto subdivided = [&](double from0, double to0, double from1, double to1) {
    AlignedParameters out;
    const std::function<void(double, double, double, double, int)> subdivide = [&](double s0, double e0, double s1,
                                                                                   double e1, int depth) {
      if (static_cast<int>(out.t0.size()) >= options.max_points) too_many();
      if (depth >= 2 && fine(f0.curve, s0, e0, options.eps) && fine(f1.curve, s1, e1, options.eps)) {
        out.t0.push_back(s0);
        out.t1.push_back(s1);
        return;
      }
      const double m0 = 0.5 * (s0 + e0), m1 = 0.5 * (s1 + e1);
      subdivide(s0, m0, s1, m1, depth + 1);
      subdivide(m0, e0, m1, e1, depth + 1);
    };
    subdivide(from0, to0, from1, to1, 0);
    return out;
  };
  AlignedParameters first_half, second_half;
  run_in_parallel([&] { first_half = subdivided(a0, b0, a1, b1); }, [&] { second_half = subdivided(b0, a0 + period0, b1, a1 + period1); });
  std::vector<double> t0 = std::move(first_half.t0), t1 = std::move(first_half.t1);
  t0.insert(t0.end(), second_half.t0.begin(), second_half.t0.end());
  t1.insert(t1.end(), second_half.t1.begin(), second_half.t1.end());
  if (static_cast<int>(t0.size()) > options.max_points) too_many();

  const int n = static_cast<int>(t0.size());
  std::vector<double> uniform(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) uniform[static_cast<std::size_t>(i)] = i;
  auto aligned = [&](const FirstCurves& f, const BaseFace& face, int k, const std::vector<double>& t, bool reversed,
                     const Vec3& normal) {
    std::vector<Vec3> points;
    std::vector<Vec2> domain_points;
    const double first = f.curve.first_param(), period = f.curve.last_param() - first;
    for (double ti : t) {
      const double turns = std::floor((ti - first) / period);
      const double s = ti - first - turns * period;
      points.push_back(f.curve.evaluate(first + s));
      // Past the curve's end, a loop around a closed face has gone one period along.
      domain_points.push_back(f.domain_curve.evaluate(first + s) + turns * f.drift);
    }
    if (face.period_u > 0.0) into_unrolled_domain(domain_points, face, k);
    auto [curve, domain] = curve_pair(points, domain_points, uniform, f.drift);
    return CurveOnBase{.curve = std::move(curve),
                       .domain_curve = std::move(domain),
                       .points = std::move(points),
                       .domain_points = std::move(domain_points),
                       .drift = f.drift,
                       .reversed = reversed,
                       .centroid = f.centroid,
                       .normal = normal};
  };
  std::optional<CurveOnBase> aligned0, aligned1;
  run_in_parallel([&] { aligned0.emplace(aligned(f0, a, 0, t0, false, n0)); }, [&] { aligned1.emplace(aligned(f1, b, 1, t1, reversed1, n1)); });
  return ConnectionCurves{.base = {std::move(*aligned0), std::move(*aligned1)},
                          .centroid_line = centroid_line,
                          .segments = n};
}

geom::PieceSamples<2> domain_samples(const CurveOnBase& curve, int segments, std::vector<double> local) {
  geom::PieceSamples<2> out(curve.domain_curve, std::move(local));
  bool unit = out.pieces() == segments;
  for (int i = 0; unit && i < segments; ++i) unit = out.first(i) == i && out.last(i) == i + 1;
  if (!unit) {
    fail(fmt::format("connection: the domain curve's {} pieces are not the {} segments [i, i + 1] of a connection curve",
                     out.pieces(), segments));
  }
  return out;
}

double connection_size(const ConnectionCurves& curves) {
  double size = 0.0;
  for (const auto& c : curves.base) {
    for (const Vec3& p : c.points) size = std::max(size, (p - curves.base[0].centroid).norm());
  }
  return size;
}

}  // namespace brep::connect
