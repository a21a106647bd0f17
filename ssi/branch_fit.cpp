#include "ssi/branch_fit.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <cmath>

#include <Eigen/Cholesky>

#include "geom/interpolation.hpp"
#include "geom/joining.hpp"

namespace brep::ssi {

namespace {

struct Fitted {
  geom::NurbsCurve3 curve;
  geom::NurbsCurve2 pa, pb;
};

std::vector<double> chord_parameters(const std::vector<SsiPoint>& points, bool closed) {
  std::vector<double> t{0.0};
  const std::size_t n = points.size();
  for (std::size_t i = 1; i < n + (closed ? 1 : 0); ++i) {
    t.push_back(t.back() + (points[i % n].point - points[i - 1].point).norm());
  }
  return t;
}

// Whether q, corrected onto the curve between the points a and b, lies near them: a corrector
// can land on another part of the curve (the plane normal to a circle meets it on the far
// side too) or across a seam.
bool between(const Vec3& a, const Vec3& q, const Vec3& b) {
  return (q - a).norm() + (b - q).norm() <= 2.0 * (b - a).norm();
}

// Points closer than this (x L) are one point to the fit.
constexpr double kSamePoint = 1e-10;

// Knot lines across which a surface is at most C1: the pcurves (and the curve, where the
// surface's shape changes there) have a jump in a second derivative, which a smooth cubic
// cannot follow; the fitted curves get a join there instead. Slots 0-3 of the state.
std::array<std::vector<double>, 4> break_knots(const SurfacePair& s) {
  std::array<std::vector<double>, 4> out;
  auto collect = [](const geom::NurbsSurface& surface, geom::Direction d, std::vector<double>& into) {
    const std::vector<double>& k = surface.knots(d);
    const int p = surface.degree(d);
    for (std::size_t i = static_cast<std::size_t>(p) + 1; i + static_cast<std::size_t>(p) + 1 < k.size();) {
      std::size_t j = i;
      while (j < k.size() && k[j] == k[i]) ++j;
      if (static_cast<int>(j - i) >= p - 1) into.push_back(k[i]);
      i = j;
    }
  };
  collect(s.a(), geom::Direction::kU, out[0]);
  collect(s.a(), geom::Direction::kV, out[1]);
  collect(s.b(), geom::Direction::kU, out[2]);
  collect(s.b(), geom::Direction::kV, out[3]);
  return out;
}

// Inserts the exact points where the branch crosses a break knot line and returns the indices
// of every point on one, ascending. A closed branch with breaks is rotated to start on one.
std::vector<std::size_t> find_breaks(const SurfacePair& s, std::vector<SsiPoint>& points, bool closed,
                                     const BranchCorrector& correct) {
  const std::array<std::vector<double>, 4> knots = break_knots(s);
  const State span = s.high() - s.low();
  // The knot line the point lies on, as slot * 1000 + knot index; -1: none.
  auto on_knot = [&](const SsiPoint& p) {
    const State x = state_of(p);
    for (int i = 0; i < 4; ++i) {
      const std::vector<double>& ks = knots[static_cast<std::size_t>(i)];
      for (std::size_t k = 0; k < ks.size(); ++k) {
        if (std::abs(x[i] - ks[k]) <= 1e-12 * span[i]) return i * 1000 + static_cast<int>(k);
      }
    }
    return -1;
  };
  std::vector<SsiPoint> out;
  const std::size_t n = points.size();
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(points[k]);
    if (k + 1 == n && !closed) break;
    const SsiPoint& next = points[(k + 1) % n];
    const State x0 = state_of(points[k]), x1 = state_of(next);
    // The crossings inside this segment, in order along it.
    std::vector<std::pair<double, std::pair<int, double>>> crossings;
    for (int i = 0; i < 4; ++i) {
      for (double kv : knots[static_cast<std::size_t>(i)]) {
        const double lo = std::min(x0[i], x1[i]), hi = std::max(x0[i], x1[i]);
        const double eps = 1e-12 * span[i];
        if (kv > lo + eps && kv < hi - eps) crossings.push_back({(kv - x0[i]) / (x1[i] - x0[i]), {i, kv}});
      }
    }
    std::sort(crossings.begin(), crossings.end());
    for (const auto& [fraction, which] : crossings) {
      Constraint c;
      c.kind = Constraint::Kind::kParameter;
      c.index = which.first;
      c.value = which.second;
      const State guess = x0 + fraction * (x1 - x0);
      const std::optional<State> x = correct(guess, c);
      if (!x) continue;
      const SsiPoint q = s.point(s.copy_near(*x, guess));
      if (!between(out.back().point, q.point, next.point)) continue;
      // Two knot lines crossed at one place (coaxial surfaces share their knots' angles).
      const double same = kSamePoint * s.size();
      if ((q.point - out.back().point).norm() > same && (q.point - next.point).norm() > same) out.push_back(q);
    }
  }
  points = std::move(out);
  // A point on a knot line is a break unless the branch runs along that line (a neighbour on
  // the same line): a tangent curve on a sphere's equator is smooth there.
  std::vector<std::size_t> breaks;
  const std::size_t m = points.size();
  for (std::size_t k = 0; k < m; ++k) {
    const int line = on_knot(points[k]);
    if (line < 0) continue;
    const bool has_prev = closed || k > 0, has_next = closed || k + 1 < m;
    const bool along = (has_prev && on_knot(points[(k + m - 1) % m]) == line) ||
                       (has_next && on_knot(points[(k + 1) % m]) == line);
    if (!along) breaks.push_back(k);
  }
  if (closed && !breaks.empty() && breaks.front() != 0) {
    std::rotate(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(breaks.front()), points.end());
    const std::size_t shift = breaks.front();
    for (std::size_t& b : breaks) b -= shift;
  }
  return breaks;
}

// The 3D points and both parameter pairs as the 7 columns of one interpolation.
Eigen::MatrixXd columns(const std::vector<SsiPoint>& points, std::size_t first, std::size_t last) {
  const std::size_t n = points.size();
  Eigen::MatrixXd v(static_cast<Eigen::Index>(last - first + 1), 7);
  for (std::size_t k = first; k <= last; ++k) {
    const SsiPoint& p = points[k % n];
    v.row(static_cast<Eigen::Index>(k - first)) << p.point.x(), p.point.y(), p.point.z(), p.uv_a[0], p.uv_a[1],
        p.uv_b[0], p.uv_b[1];
  }
  return v;
}

Fitted fit(const std::vector<SsiPoint>& points, bool closed, const std::vector<double>& t,
           const std::vector<std::size_t>& breaks) {
  const std::size_t n = points.size();
  if (closed && breaks.empty()) {
    const geom::InterpolatedColumns s = geom::interpolate_cubic_columns(columns(points, 0, n - 1), true, t);
    return {geom::curve_of_columns<3>(s, 0), geom::curve_of_columns<2>(s, 3), geom::curve_of_columns<2>(s, 5)};
  }
  // Open runs between consecutive breaks (a closed branch returns to its first point).
  const std::size_t last = closed ? n : n - 1;
  std::vector<std::size_t> cuts{0};
  for (std::size_t b : breaks) {
    if (b > cuts.back() && b < last) cuts.push_back(b);
  }
  cuts.push_back(last);
  std::vector<geom::NurbsCurve3> curve;
  std::vector<geom::NurbsCurve2> pa, pb;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const geom::InterpolatedColumns s = geom::interpolate_cubic_columns(
        columns(points, cuts[c], cuts[c + 1]), false,
        std::span<const double>(t.data() + cuts[c], cuts[c + 1] - cuts[c] + 1));
    curve.push_back(geom::curve_of_columns<3>(s, 0));
    pa.push_back(geom::curve_of_columns<2>(s, 3));
    pb.push_back(geom::curve_of_columns<2>(s, 5));
  }
  const double tol = 1e-6 * (1.0 + t.back());
  return {geom::join<3>(curve, tol), geom::join<2>(pa, tol), geom::join<2>(pb, tol)};
}

struct SpanError {
  double curve = 0.0, pa = 0.0, pb = 0.0;
  double worst_t = 0.0;
  double worst = 0.0;
};

// The distance from c to the surface near its parameters uv: |S(uv) - c| splits into the part
// along the normal, which is the distance up to second order in the part along the surface
// (itself at most the pcurve's deviation, 1e-9 or so: its square is far below rounding).
std::pair<double, double> deviations(const geom::NurbsSurface& surface, const Vec2& uv, const Vec3& c) {
  const geom::SurfaceD1 d = surface.evaluate_d1(uv[0], uv[1]);
  const Vec3 n = d.du.cross(d.dv);
  const double offset = (d.point - c).norm();
  const double along_normal = n.norm() > 0.0 ? std::abs((d.point - c).dot(n)) / n.norm() : offset;
  return {offset, along_normal};
}

// A cubic interpolant strays most between its data points: measured at each span's middle.
SpanError measure_span(const SurfacePair& s, const Fitted& f, double t0, double t1) {
  SpanError e;
  const double t = 0.5 * (t0 + t1);
  const Vec3 c = f.curve.evaluate(t);
  const auto [da, ca] = deviations(s.a(), f.pa.evaluate(t), c);
  const auto [db, cb] = deviations(s.b(), f.pb.evaluate(t), c);
  e.curve = std::max(ca, cb);
  e.pa = da;
  e.pb = db;
  e.worst = std::max({da, db, e.curve});
  e.worst_t = t;
  return e;
}

// A point on top of its predecessor (a contact's point added at a branch end the march had
// already reached, a tangent curve's corrector landing twice on one place) would give the
// interpolation two equal parameters; the first copy stays (an end keeps its place).
void drop_repeated_points(const SurfacePair& s, std::vector<SsiPoint>& points, bool closed) {
  const double same = kSamePoint * s.size();
  std::vector<SsiPoint> kept;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const bool last = k + 1 == points.size();
    if (!kept.empty() && (points[k].point - kept.back().point).norm() <= same) {
      if (last && !closed) kept.back() = points[k];  // the end point is the one to keep
      continue;
    }
    kept.push_back(points[k]);
  }
  if (closed && kept.size() > 1 && (kept.back().point - kept.front().point).norm() <= same) kept.pop_back();
  points = std::move(kept);
}

}  // namespace

void fit_branch(const SurfacePair& s, SsiBranch& branch, const BranchCorrector& correct) {
  const double target = s.fit_target();
  auto& points = branch.points;
  drop_repeated_points(s, points, branch.closed);
  for (int round = 0;; ++round) {
    const std::vector<std::size_t> breaks = find_breaks(s, points, branch.closed, correct);
    const std::vector<double> t = chord_parameters(points, branch.closed);
    const Fitted f = fit(points, branch.closed, t, breaks);
    branch.curve_deviation = branch.pcurve_a_deviation = branch.pcurve_b_deviation = 0.0;
    std::vector<std::pair<std::size_t, double>> inserts;  // after point k, at parameter t
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      const SpanError e = measure_span(s, f, t[k], t[k + 1]);
      branch.curve_deviation = std::max(branch.curve_deviation, e.curve);
      branch.pcurve_a_deviation = std::max(branch.pcurve_a_deviation, e.pa);
      branch.pcurve_b_deviation = std::max(branch.pcurve_b_deviation, e.pb);
      if (e.worst > target) inserts.emplace_back(k, e.worst_t);
    }
    branch.curve = f.curve;
    branch.pcurve_a = f.pa;
    branch.pcurve_b = f.pb;
    branch.fit_converged = inserts.empty();
    if (inserts.empty() || round >= s.options().max_refinements) return;
    // Corrected points at the worst places, inserted from the back so indices stay valid.
    for (auto it = inserts.rbegin(); it != inserts.rend(); ++it) {
      const auto [k, at] = *it;
      const Vec2 ua = f.pa.evaluate(at), ub = f.pb.evaluate(at);
      const State x0(ua[0], ua[1], ub[0], ub[1]);
      Constraint c;
      c.origin = f.curve.evaluate(at);
      c.normal = f.curve.tangent(at);
      const std::optional<State> x = correct(x0, c);
      if (!x) continue;
      const SsiPoint q = s.point(s.copy_near(*x, x0));
      // Only strictly between its neighbours along the curve: never a reordering.
      const Vec3& before = points[k].point;
      const Vec3& after = points[(k + 1) % points.size()].point;
      if ((q.point - before).dot(c.normal) <= 0.0 || (after - q.point).dot(c.normal) <= 0.0) continue;
      if (!between(before, q.point, after)) continue;
      points.insert(points.begin() + static_cast<std::ptrdiff_t>(k + 1), q);
    }
  }
}

}  // namespace brep::ssi
