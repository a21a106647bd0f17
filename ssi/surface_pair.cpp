#include "ssi/surface_pair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "geom/bounds.hpp"

namespace brep::ssi {

namespace {

// Control points this close (x L) are one point: a seam's two rows, a pole's row.
constexpr double kSameControlPoint = 1e-12;
// What distances computed from coordinates of magnitude m can resolve, in roundings of m: a
// point's gap is a difference of two evaluations, each a few roundings off, and Newton aims at
// a tenth of the point tolerance; a fit's deviation is measured once per sample.
constexpr double kPointRoundings = 64.0;
constexpr double kFitRoundings = 8.0;

}  // namespace

SurfacePair::SurfacePair(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const SsiOptions& options)
    : a_(a), b_(b), options_(options) {
  geom::Box3 box = geom::tight_box(a);
  box.extend(geom::tight_box(b));
  size_ = std::max(box.diagonal(), 1e-300);
  const double rounding = std::numeric_limits<double>::epsilon() *
                          std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  point_floor_ = kPointRoundings * rounding;
  fit_floor_ = kFitRoundings * rounding;
  low_ << a.first_u(), a.first_v(), b.first_u(), b.first_v();
  high_ << a.last_u(), a.last_v(), b.last_u(), b.last_v();
  const double same = kSameControlPoint * size_;
  for (int k = 0; k < 4; ++k) {
    const geom::NurbsSurface& surface = k < 2 ? a : b;
    const geom::Direction d = k % 2 == 0 ? geom::Direction::kU : geom::Direction::kV;
    // Control rows at the two ends of d, and each row's own spread.
    const int count = surface.count(d), across = surface.count(d == geom::Direction::kU ? geom::Direction::kV
                                                                                         : geom::Direction::kU);
    auto at = [&](int i, int j) {
      return d == geom::Direction::kU ? surface.control_point(i, j) : surface.control_point(j, i);
    };
    bool closed = true;
    for (int j = 0; j < across && closed; ++j) closed = (at(0, j) - at(count - 1, j)).norm() <= same;
    if (closed) period_[k] = high_[k] - low_[k];
    for (int side = 0; side < 2; ++side) {
      const int i = side == 0 ? 0 : count - 1;
      bool point = true;
      for (int j = 1; j < across && point; ++j) point = (at(i, j) - at(i, 0)).norm() <= same;
      degenerate_[k][side] = point;
    }
  }
}

bool SurfacePair::on_pole(const State& x, int k) const {
  const double eps = 1e-12 * (high_[k] - low_[k]);
  return (degenerate_[k][0] && x[k] <= low_[k] + eps) || (degenerate_[k][1] && x[k] >= high_[k] - eps);
}

bool SurfacePair::on_pole(const State& x) const {
  for (int k = 0; k < 4; ++k) {
    if (on_pole(x, k)) return true;
  }
  return false;
}

bool SurfacePair::inside(const State& x, double slack) const {
  for (int k = 0; k < 4; ++k) {
    const double s = slack * (high_[k] - low_[k]);
    if (x[k] < low_[k] - s || x[k] > high_[k] + s) return false;
  }
  return true;
}

State SurfacePair::clamped(const State& x) const { return x.cwiseMax(low_).cwiseMin(high_); }

Vec2 SurfacePair::foot_across_b_seam(Vec2 foot, const Vec3& p) const {
  // Searched again from the given foot first: local_foot stops at its iteration bound, and the
  // second search sharpens what the first left (without it a tangent line between parallel
  // cylinders and a sphere's contact inside a sphere lost their fits: seed 2 cases 13, 45).
  foot = local_foot(b_, foot, p);
  // Kept in the domain, the search cannot cross B's seam: a point just across it would get a
  // foot stuck on the seam. From the seam's other copy it can go on.
  for (int i = 0; i < 2; ++i) {
    const int k = 2 + i;
    if (!(period_[k] > 0.0)) continue;
    const double eps = 1e-12 * period_[k];
    const bool at_low = foot[i] <= low_[k] + eps, at_high = foot[i] >= high_[k] - eps;
    if (!at_low && !at_high) continue;
    Vec2 other_start = foot;
    other_start[i] = at_low ? high_[k] : low_[k];
    const Vec2 other = local_foot(b_, other_start, p);
    if ((b_.evaluate(other[0], other[1]) - p).norm() < (b_.evaluate(foot[0], foot[1]) - p).norm()) foot = other;
  }
  return foot;
}

State SurfacePair::copy_near(State x, const State& near) const {
  for (int k = 0; k < 4; ++k) {
    const double p = period_[k];
    if (p <= 0.0) continue;
    for (const double other : {x[k] - p, x[k] + p}) {
      const double reach = 1e-12 * p;  // a seam point's other copy, up to rounding
      if (other >= low_[k] - reach && other <= high_[k] + reach && std::abs(other - near[k]) < std::abs(x[k] - near[k])) {
        x[k] = std::clamp(other, low_[k], high_[k]);
      }
    }
  }
  return x;
}

std::optional<State> SurfacePair::correct(const State& x0, const Constraint& c, double tolerance) const {
  State x = clamped(x0);
  const double tol = tolerance > 0.0 ? tolerance : 0.1 * point_tolerance();
  for (int iteration = 0; iteration < options_.max_newton; ++iteration) {
    const geom::SurfaceD1 sa = a_.evaluate_d1(x[0], x[1]);
    const geom::SurfaceD1 sb = b_.evaluate_d1(x[2], x[3]);
    Eigen::Matrix4d j;
    Eigen::Vector4d f;
    j.block<3, 1>(0, 0) = sa.du;
    j.block<3, 1>(0, 1) = sa.dv;
    j.block<3, 1>(0, 2) = -sb.du;
    j.block<3, 1>(0, 3) = -sb.dv;
    f.head<3>() = sa.point - sb.point;
    if (c.kind == Constraint::Kind::kPlane) {
      j.row(3) << c.normal.dot(sa.du), c.normal.dot(sa.dv), 0.0, 0.0;
      f[3] = c.normal.dot(sa.point - c.origin);
    } else {
      j.row(3).setZero();
      j(3, c.index) = 1.0;
      f[3] = x[c.index] - c.value;
    }
    // Converged: on both surfaces and on the constraint (a parameter row is in parameter units,
    // compared at the parameter's share of the tolerance).
    const double row_tol = c.kind == Constraint::Kind::kPlane ? tol : 1e-14 * (high_[c.index] - low_[c.index]);
    if (f.head<3>().norm() <= tol && std::abs(f[3]) <= row_tol) return x;
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(j);
    const State dx = lu.solve(f);
    if (!dx.allFinite()) return std::nullopt;
    x = clamped(x - dx);
  }
  return std::nullopt;
}

PairFrame SurfacePair::frame(const State& x) const {
  PairFrame f;
  f.a = a_.evaluate_d2(x[0], x[1]);
  f.b = b_.evaluate_d2(x[2], x[3]);
  f.na = a_.normal(x[0], x[1]);
  f.nb = b_.normal(x[2], x[3]);
  const Vec3 t = f.na.cross(f.nb);
  f.sine = t.norm();
  f.tangent = f.sine > 0.0 ? Vec3(t / f.sine) : Vec3(Vec3::Zero());
  return f;
}

SsiPoint SurfacePair::point(const State& x) const {
  SsiPoint p;
  p.point = 0.5 * (a_.evaluate(x[0], x[1]) + b_.evaluate(x[2], x[3]));
  p.uv_a = x.head<2>();
  p.uv_b = x.tail<2>();
  p.sine = a_.normal(x[0], x[1]).cross(b_.normal(x[2], x[3])).norm();
  if (p.sine < options_.tangent_sine) p.flags |= kTangential;
  const double eps = 1e-12;
  auto on_edge = [&](int k) {
    const double span = high_[k] - low_[k];
    return x[k] <= low_[k] + eps * span || x[k] >= high_[k] - eps * span;
  };
  if (on_edge(0) || on_edge(1)) p.flags |= kOnBoundaryA;
  if (on_edge(2) || on_edge(3)) p.flags |= kOnBoundaryB;
  return p;
}

Vec2 local_foot(const geom::NurbsSurface& s, Vec2 uv, const Vec3& p, int iterations) {
  for (int k = 0; k < iterations; ++k) {
    const geom::SurfaceD1 d = s.evaluate_d1(uv[0], uv[1]);
    Eigen::Matrix<double, 3, 2> j;
    j << d.du, d.dv;
    const Eigen::Matrix2d n = j.transpose() * j;
    if (!(n.determinant() > 0.0)) break;
    const Vec2 step = n.ldlt().solve(j.transpose() * (d.point - p));
    uv -= step;
    uv[0] = std::clamp(uv[0], s.first_u(), s.last_u());
    uv[1] = std::clamp(uv[1], s.first_v(), s.last_v());
    if (step.norm() <= 1e-15 * (1.0 + uv.norm())) break;
  }
  return uv;
}

bool SurfacePair::tangential(const PairFrame& f) const {
  // Within the point tolerance of a tangency the surfaces stay closer than the tolerance for
  // sqrt(2 tol / k) along the surface, where the sine is up to sqrt(2 tol k): no marching there.
  const double k = max_principal_curvature(f.a, f.na) + max_principal_curvature(f.b, f.nb);
  return f.sine < std::max(options_.tangent_sine, std::sqrt(2.0 * point_tolerance() * k));
}

double max_principal_curvature(const geom::SurfaceD2& s, const Vec3& n) {
  const double e = s.du.dot(s.du), f = s.du.dot(s.dv), g = s.dv.dot(s.dv);
  const double det = e * g - f * f;
  if (!(det > 0.0)) return 0.0;
  const double l = s.duu.dot(n), m = s.duv.dot(n), nn = s.dvv.dot(n);
  const double k = (l * nn - m * m) / det, h = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  return std::abs(h) + std::sqrt(std::max(0.0, h * h - k));
}

Vec2 surface_rates(const Vec3& su, const Vec3& sv, const Vec3& t) {
  const double e = su.dot(su), f = su.dot(sv), g = sv.dot(sv);
  const double det = e * g - f * f;
  if (!(det > 0.0)) return Vec2::Zero();
  const double a = su.dot(t), b = sv.dot(t);
  return Vec2((g * a - f * b) / det, (e * b - f * a) / det);
}

State SurfacePair::parameter_rates(const PairFrame& f, const Vec3& t) const {
  State r;
  r.head<2>() = surface_rates(f.a.du, f.a.dv, t);
  r.tail<2>() = surface_rates(f.b.du, f.b.dv, t);
  return r;
}

}  // namespace brep::ssi
