#include "ssi/tangent_curve.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/QR>

#include "ssi/contact.hpp"

namespace brep::ssi {

namespace {

// Gauss-Newton iterations per corrected point and the relative parameter step that counts as
// converged.
constexpr int kCorrectorIterations = 20;
constexpr double kConverged = 1e-14;
// The tangent may turn this much per step (radians), and steps are at most this (x L).
constexpr double kMaxTurn = 0.1;
constexpr double kMaxStep = 0.02;

struct Corrected {
  State x;
  Vec3 point;
};

std::optional<Corrected> correct(const SurfacePair& s, const State& x0, const Constraint& c) {
  const geom::NurbsSurface& a = s.a();
  Vec2 uv = x0.head<2>(), foot = x0.tail<2>();
  const double hu = 1e-7 * (a.last_u() - a.first_u()), hv = 1e-7 * (a.last_v() - a.first_v());
  const State span = s.high() - s.low();
  for (int k = 0; k < kCorrectorIterations; ++k) {
    const auto r = parallel_residual(s, uv, foot);
    if (!r) return std::nullopt;
    foot = r->second;
    const geom::SurfaceD1 d = a.evaluate_d1(uv[0], uv[1]);
    const auto ru = parallel_residual(s, uv + Vec2(hu, 0.0), foot);
    const auto rv = parallel_residual(s, uv + Vec2(0.0, hv), foot);
    if (!ru || !rv) return std::nullopt;
    // Rows: the two parallel conditions (made lengths by the factor L), and the constraint.
    Eigen::Matrix<double, 3, 2> j;
    Eigen::Vector3d f;
    const double w = s.size();
    j.row(0) << w * (ru->first[0] - r->first[0]) / hu, w * (rv->first[0] - r->first[0]) / hv;
    j.row(1) << w * (ru->first[1] - r->first[1]) / hu, w * (rv->first[1] - r->first[1]) / hv;
    f[0] = w * r->first[0];
    f[1] = w * r->first[1];
    if (c.kind == Constraint::Kind::kPlane) {
      j.row(2) << c.normal.dot(d.du), c.normal.dot(d.dv);
      f[2] = c.normal.dot(d.point - c.origin);
    } else if (c.index < 2) {
      j.row(2) << (c.index == 0 ? 1.0 : 0.0), (c.index == 1 ? 1.0 : 0.0);
      f[2] = uv[c.index] - c.value;
    } else {
      const int i = c.index - 2;  // a parameter of B: through the foot point's rates
      j.row(2) << (ru->second[i] - r->second[i]) / hu, (rv->second[i] - r->second[i]) / hv;
      f[2] = foot[i] - c.value;
    }
    const Vec2 step = j.colPivHouseholderQr().solve(f);
    if (!step.allFinite()) return std::nullopt;
    // Clamped, not rejected: a tangent curve can run along a seam or edge of A's domain.
    uv -= step;
    uv[0] = std::clamp(uv[0], a.first_u(), a.last_u());
    uv[1] = std::clamp(uv[1], a.first_v(), a.last_v());
    if (std::abs(step[0]) <= kConverged * span[0] && std::abs(step[1]) <= kConverged * span[1]) break;
  }
  const Vec2 final_foot = local_foot(s.b(), foot, a.evaluate(uv[0], uv[1]));
  const State x(uv[0], uv[1], final_foot[0], final_foot[1]);
  const Vec3 pa = a.evaluate(uv[0], uv[1]), pb = s.b().evaluate(final_foot[0], final_foot[1]);
  // Still touching, within the tolerance of both surfaces from the mean point: the tangency
  // may end (the surfaces part, or B's domain ends).
  if ((pa - pb).norm() > 2.0 * s.point_tolerance()) return std::nullopt;
  return Corrected{x, 0.5 * (pa + pb)};
}

// Where the step from x towards `target` (A's parameters predicted as `guess`) leaves A's
// domain, or B's (B's foot point of the target on an edge): the curve's point on that edge.
std::optional<Corrected> edge_end(const SurfacePair& s, const State& x, const State& guess, const Vec3& target) {
  State predicted = guess;
  const Vec2 foot = local_foot(s.b(), x.tail<2>(), target);
  predicted[2] = foot[0];
  predicted[3] = foot[1];
  for (int k = 0; k < 4; ++k) {
    const double eps = 1e-12 * (s.high()[k] - s.low()[k]);
    const bool low = predicted[k] <= s.low()[k] + eps, high = predicted[k] >= s.high()[k] - eps;
    if (!low && !high) continue;
    // Already on that edge (a tangent line along A's seam): the step runs along it, and it is
    // another edge that the step crosses.
    if ((low && x[k] <= s.low()[k] + eps) || (high && x[k] >= s.high()[k] - eps)) continue;
    Constraint c;
    c.kind = Constraint::Kind::kParameter;
    c.index = k;
    c.value = low ? s.low()[k] : s.high()[k];
    State start = s.clamped(predicted);
    if (k >= 2) {
      // B's domain ends before the step does. From beyond it the constraint would have no
      // slope (B's foot stays clamped on the edge) and the correction would keep A's predicted
      // parameters, the whole step on (a tangent line touching B up to B's end stopped a
      // point tolerance short of it, then a step short of it): start where B's parameter, at
      // its rate along the step, reaches the edge.
      const Vec3 p = s.point(x).point;
      const geom::SurfaceD1 db = s.b().evaluate_d1(x[2], x[3]);
      const double rate = surface_rates(db.du, db.dv, target - p)[k - 2];
      const double fraction = rate != 0.0 ? (c.value - x[k]) / rate : -1.0;
      if (fraction > 0.0 && fraction <= 1.0) {
        start.head<2>() = s.clamped(State(x[0] + fraction * (guess[0] - x[0]), x[1] + fraction * (guess[1] - x[1]), x[2], x[3])).head<2>();
      }
      start.tail<2>() = x.tail<2>();
    }
    if (const std::optional<Corrected> e = correct(s, State(start[0], start[1], x[2], x[3]), c)) return e;
  }
  return std::nullopt;
}

struct Half {
  std::vector<State> states;
  bool closed = false;
};

Half march(const SurfacePair& s, const State& start, double sign) {
  Half half;
  half.states.push_back(start);
  State x = start;
  Vec3 p = s.point(x).point;
  const Vec3 p0 = p;
  Vec3 t = sign * tangent_curve_direction(relative_curvature(s, x));
  double h = 1e-3 * s.size();
  const double floor = s.point_tolerance();  // halvings end within the tolerance of an edge
  for (int k = 0; k < s.options().max_points; ++k) {
    bool advanced = false;
    while (!advanced && h >= floor) {
      const Vec3 target = p + h * t;
      const geom::SurfaceD1 d = s.a().evaluate_d1(x[0], x[1]);
      const Vec2 ra = surface_rates(d.du, d.dv, t);
      Constraint plane;
      plane.normal = t;
      plane.origin = target;
      const State guess(x[0] + h * ra[0], x[1] + h * ra[1], x[2], x[3]);
      const std::optional<Corrected> c = correct(s, guess, plane);
      if (!c || (c->point - p).norm() < 0.5 * h || (c->point - p).norm() > 1.5 * h) {
        // The step may leave a domain: then the curve ends on that edge.
        if (const std::optional<Corrected> e = edge_end(s, x, guess, target); e && (e->point - p).dot(t) > 0.0 &&
                                                                             (e->point - p).norm() <= 1.5 * h) {
          half.states.push_back(e->x);
          return half;
        }
        h *= 0.5;
        continue;
      }
      Vec3 tn = tangent_curve_direction(relative_curvature(s, c->x));
      if (tn.dot(t) < 0.0) tn = -tn;
      if (tn.dot(t) < std::cos(2.0 * kMaxTurn)) {
        h *= 0.5;
        continue;
      }
      if (half.states.size() >= 3 && (p0 - p).dot(t) > 0.0 && (p0 - c->point).dot(t) <= 0.0 &&
          (p0 - p).norm() <= 1.5 * h) {
        half.closed = true;
        return half;
      }
      // The next step from the turn of this one, as the transversal marcher's sagitta bound.
      const double turn = std::acos(std::clamp(tn.dot(t), -1.0, 1.0));
      x = c->x;
      p = c->point;
      t = tn;
      half.states.push_back(x);
      const double kappa = turn / h;
      double next = std::min(2.0 * h, kMaxStep * s.size());
      if (kappa > 0.0) {
        const double rho = 1.0 / kappa;
        next = std::min({next, kMaxTurn * rho,
                         std::pow(76.8 * s.fit_target() * rho * rho * rho, 0.25)});
      }
      h = next;
      advanced = true;
    }
    if (!advanced) return half;
  }
  return half;
}

}  // namespace

std::optional<State> correct_on_tangent_curve(const SurfacePair& s, const State& x0, const Constraint& c) {
  const std::optional<Corrected> r = correct(s, x0, c);
  return r ? std::optional<State>(r->x) : std::nullopt;
}

Trace trace_tangent_curve(const SurfacePair& s, const State& x) {
  Trace trace;
  Half forward = march(s, x, 1.0);
  if (forward.closed) {
    trace.states = std::move(forward.states);
    trace.closed = true;
    trace.start = trace.end = EndKind::kClosed;
  } else {
    Half backward = march(s, x, -1.0);
    trace.states.assign(backward.states.rbegin(), backward.states.rend());
    trace.states.insert(trace.states.end(), forward.states.begin() + 1, forward.states.end());
    trace.start = trace.end = EndKind::kBoundary;
  }
  // Curvature from each point's neighbours (the circle through three points).
  const std::size_t n = trace.states.size();
  std::vector<Vec3> p;
  for (const State& y : trace.states) p.push_back(s.point(y).point);
  trace.curvature.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!trace.closed && (k == 0 || k + 1 == n)) continue;
    const Vec3& a = p[(k + n - 1) % n];
    const Vec3& b = p[k];
    const Vec3& c = p[(k + 1) % n];
    const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
    if (ab * bc * ca > 0.0) trace.curvature[k] = 2.0 * (b - a).cross(c - a).norm() / (ab * bc * ca);
  }
  if (n >= 3 && !trace.closed) {
    trace.curvature.front() = trace.curvature[1];
    trace.curvature.back() = trace.curvature[n - 2];
  }
  return trace;
}

}  // namespace brep::ssi
