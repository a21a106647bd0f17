#include "ssi/march.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::ssi {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A march that stalls where the sine is below this ends at a contact instead of failing.
constexpr double kStallContactSine = 1e-3;
// A parameter whose change moves the point less than this fraction of the step is not
// leaving its domain (rounding across an edge the branch runs along).
constexpr double kAlongEdge = 1e-6;
// An exit across a bound that moves the point less than this fraction of the step is shallow.
constexpr double kShallowExit = 1e-2;
// Steps shorter than this (x L) ignore the pcurves' turn: a branch through a pole turns its
// pcurve abruptly however short the step.
constexpr double kParameterTurnFloor = 1e-6;
// A corrected point this far (a fraction of the parameter's range) from its prediction jumped.
constexpr double kMaxParameterJump = 0.25;

// How much a pcurve's velocity changes between two rate vectors, relative to its size: its
// turn in radians for small changes, and the change of its speed too.
double relative_change(const Vec2& a, const Vec2& b) {
  const double scale = std::max(a.norm(), b.norm());
  return scale > 0.0 ? (b - a).norm() / scale : 0.0;
}

// The larger change of the two pcurves' velocities between two rate vectors.
double pcurve_turn(const State& before, const State& after) {
  return std::max(relative_change(before.head<2>(), after.head<2>()),
                  relative_change(before.tail<2>(), after.tail<2>()));
}

// Normal curvature of a surface along the unit tangent t (rates (a, b)).
double normal_curvature(const geom::SurfaceD2& s, const Vec3& n, const Vec3& t) {
  const Vec2 r = surface_rates(s.du, s.dv, t);
  return s.duu.dot(n) * r[0] * r[0] + 2.0 * s.duv.dot(n) * r[0] * r[1] + s.dvv.dot(n) * r[1] * r[1];
}

std::string place(const SurfacePair& s, const State& x) {
  const Vec3 p = s.a().evaluate(x[0], x[1]);
  return fmt::format("A(u, v) = ({:.9g}, {:.9g}), B(u, v) = ({:.9g}, {:.9g}), point ({:.9g}, {:.9g}, {:.9g})", x[0],
                     x[1], x[2], x[3], p.x(), p.y(), p.z());
}

struct HalfTrace {
  std::vector<State> states;
  std::vector<double> curvature;
  bool closed = false;
  EndKind end = EndKind::kBoundary;
};

class Marcher {
 public:
  Marcher(const SurfacePair& s) : s_(s), o_(s.options()), size_(s.size()) {}

  HalfTrace run(const State& seed, double sign) const {
    HalfTrace half;
    State x = seed;
    PairFrame f = s_.frame(x);
    Vec3 t = sign * f.tangent;
    half.states.push_back(x);
    half.curvature.push_back(intersection_curvature(f, t));
    const Vec3 p0 = 0.5 * (f.a.point + f.b.point);
    double h = step_limit(f, t, kInfinity);
    for (std::size_t k = 0;; ++k) {
      o_.budget.check("ssi: marching a branch");
      if (half.states.size() > static_cast<std::size_t>(o_.max_points)) {
        throw Error(ErrorCode::kNotConverged,
                    fmt::format("ssi: a branch has more than {} points, at {}", o_.max_points, place(s_, x)));
      }
      const Vec3 p = 0.5 * (f.a.point + f.b.point);
      const State rate = s_.parameter_rates(f, t);
      h = step_limit(f, t, 2.0 * h);
      bool advanced = false;
      for (int halving = 0; halving <= o_.max_halvings && !advanced; ++halving, h *= advanced ? 1.0 : 0.5) {
        State predicted = x + h * rate;
        // A branch that runs along a domain edge (a meridian on a sphere's seam) has a zero
        // rate across it up to rounding: it stays on the edge instead of leaving.
        const double speed[4] = {f.a.du.norm(), f.a.dv.norm(), f.b.du.norm(), f.b.dv.norm()};
        bool along_edge[4];
        for (int i = 0; i < 4; ++i) {
          along_edge[i] = speed[i] * std::abs(h * rate[i]) <= kAlongEdge * h;
          if (along_edge[i]) predicted[i] = std::clamp(predicted[i], s_.low()[i], s_.high()[i]);
        }
        // The corrector's plane: normal to the tangent, a step ahead.
        Constraint step_plane;
        step_plane.normal = t;
        step_plane.origin = p + h * t;
        // Touching a domain's edge from inside (a circle inscribed in a plane's rectangle):
        // the predictor leaves by the step's sagitta, the curve does not. Corrected from the
        // domain's nearest point (the corrector keeps to the domains), the step goes on when
        // it lands off every edge the prediction crossed.
        std::optional<State> y;
        if (!s_.inside(predicted)) {
          State within = predicted;
          for (int i = 0; i < 4; ++i) within[i] = std::clamp(within[i], s_.low()[i], s_.high()[i]);
          y = s_.correct(within, step_plane);
          bool touching = y && !jumps(within, *y);
          for (int i = 0; i < 4 && touching; ++i) {
            const bool at_edge = (*y)[i] <= s_.low()[i] || (*y)[i] >= s_.high()[i];
            touching = !(within[i] != predicted[i] && at_edge);
          }
          if (touching) predicted = within;
        } else {
          y = s_.correct(predicted, step_plane);
        }
        if (!s_.inside(predicted)) {
          const std::vector<Exit> exits = exit_points(x, rate, h, along_edge, speed);
          if (exits.front().fraction <= 0.0) return half;  // leaving the domain at once: nothing to add
          const std::optional<State> y_end = end_on_bound(x, rate, h, exits);
          if (!y_end) continue;
          const PairFrame g = s_.frame(*y_end);
          const Vec3 q = 0.5 * (g.a.point + g.b.point);
          if ((q - p).dot(t) <= 0.0 || (q - p).norm() > 1.5 * h) continue;
          half.states.push_back(*y_end);
          half.curvature.push_back(intersection_curvature(g, sign * g.tangent));
          half.end = EndKind::kBoundary;
          return half;
        }
        if (!y || !s_.inside(*y) || jumps(predicted, *y)) continue;
        const PairFrame g = s_.frame(*y);
        const Vec3 q = 0.5 * (g.a.point + g.b.point);
        const double chord = (q - p).norm();
        const Vec3 tn = sign * g.tangent;
        if (chord < 0.5 * h || chord > 1.5 * h) continue;
        if (!s_.tangential(g) && (tn.dot(t) < std::cos(2.0 * o_.max_turn))) continue;
        // The pcurves must turn slowly too: near a pole a short 3D step sweeps a long way
        // round in parameters, and the fitted pcurves need the points there.
        if (h > kParameterTurnFloor * size_ && pcurve_turn(rate, s_.parameter_rates(g, tn)) > 2.0 * o_.max_turn) continue;
        // Closed: the step passed the start's normal plane, and the curve meets that plane
        // at the start. (The chord alone misses the start by up to its sagitta, far more than
        // the reach: a loop would run a second lap before a chord happened to pass close.)
        if (half.states.size() >= 3 && (p0 - p).dot(t) > 0.0 && (p0 - q).dot(t) <= 0.0 && closes_at(p0, t, x, *y, p, q, h, g.sine)) {
          half.closed = true;
          half.end = EndKind::kClosed;
          return half;
        }
        x = *y;
        f = g;
        half.states.push_back(x);
        if (s_.tangential(f)) {
          half.curvature.push_back(0.0);
          half.end = EndKind::kContact;
          return half;
        }
        t = tn;
        half.curvature.push_back(intersection_curvature(f, t));
        advanced = true;
      }
      if (!advanced && f.sine < kStallContactSine) {
        // Stalled where the surfaces are nearly tangent: a contact the tangent test missed.
        half.end = EndKind::kContact;
        return half;
      }
      if (!advanced) {
        throw Error(ErrorCode::kNotConverged,
                    fmt::format("ssi: marching stalled (step below {:.3g}) at {}", h, place(s_, x)));
      }
    }
  }

 private:
  struct Exit {
    int index = 0;
    double bound = 0.0;
    double fraction = 1.0;  // of the step where the first parameter reaches its bound
  };

  // Whether the corrector moved a parameter a quarter of its range away from the prediction:
  // next to a pole, where one parameter is free, Newton can land on another meridian, and
  // the branch would run on along a curve it does not continue in the domain. The step is
  // halved instead, until it reaches the pole as a boundary.
  bool jumps(const State& predicted, const State& y) const {
    for (int i = 0; i < 4; ++i) {
      if (std::abs(y[i] - predicted[i]) > kMaxParameterJump * (s_.high()[i] - s_.low()[i])) return true;
    }
    return false;
  }

  // The bounds the step leaves the domains by, in the order to end on them: the bounds it
  // crosses steeply first, each set by where the step reaches them. A bound the step runs
  // nearly along (the curve touches that edge) is a poor place to end: the corrector onto it is
  // ill-conditioned (a cylinder's seam where the curve also touches a plane's edge).
  // Parameters that only round across an edge the branch runs along (`along_edge`) do not
  // leave (two planes meeting along a box edge).
  std::vector<Exit> exit_points(const State& x, const State& rate, double h, const bool (&along_edge)[4],
                                const double (&speed)[4]) const {
    std::vector<std::pair<bool, Exit>> found;  // (shallow, exit)
    for (int k = 0; k < 4; ++k) {
      const double d = h * rate[k];
      if (d == 0.0 || along_edge[k]) continue;
      if (x[k] + d <= s_.high()[k] && x[k] + d >= s_.low()[k]) continue;
      const double bound = d > 0.0 ? s_.high()[k] : s_.low()[k];
      found.push_back({std::abs(d) * speed[k] < kShallowExit * h, {k, bound, std::max(0.0, (bound - x[k]) / d)}});
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? b.first : a.second.fraction < b.second.fraction;
    });
    std::vector<Exit> exits;
    for (const auto& [shallow, e] : found) exits.push_back(e);
    if (exits.empty()) exits.push_back(Exit{});
    // A parameter already on its bound and moving out: the step leaves at once.
    Exit& e = exits.front();
    if (e.fraction * h * std::abs(rate[e.index]) <= 1e-14 * (s_.high()[e.index] - s_.low()[e.index])) e.fraction = 0.0;
    return exits;
  }

  // The branch's end on the first of `exits` it crosses there: an end where the curve runs
  // along the bound only touches it (Newton lands a square root of the tolerance off the
  // point of contact), and the next bound is tried (a plane's edge touched where a sphere's
  // seam crosses; the branch ends on the seam). With none crossed, or where a later bound
  // gives no end, the first end found (none where the first bound gives none: the step is
  // halved).
  std::optional<State> end_on_bound(const State& x, const State& rate, double h, const std::vector<Exit>& exits) const {
    std::optional<State> first;
    for (const Exit& exit : exits) {
      const State from = x + exit.fraction * h * rate;
      Constraint c;
      c.kind = Constraint::Kind::kParameter;
      c.index = exit.index;
      c.value = exit.bound;
      std::optional<State> end = s_.correct(from, c);
      const bool pole = s_.degenerate(exit.index, exit.bound == s_.high()[exit.index]);
      if (!end && pole) end = pole_end(from, exit);
      if (!end) return first;
      if (pole || crosses(*end, exit.index)) return end;
      if (!first) first = end;
    }
    return first;
  }

  // Whether the intersection curve at x crosses the iso-line of parameter `index` rather than
  // running along it.
  bool crosses(const State& x, int index) const {
    const PairFrame f = s_.frame(x);
    const State r = s_.parameter_rates(f, f.tangent);
    const geom::SurfaceD2& on = index < 2 ? f.a : f.b;
    const double speed = (index % 2 == 0 ? on.du : on.dv).norm();
    return speed * std::abs(r[index]) >= kShallowExit;
  }

  // The branch reaches a pole: the corrector is singular there (one parameter is free), so the
  // end is the pole itself, with the free parameter as predicted and the other surface's
  // parameters at its foot point.
  std::optional<State> pole_end(State x, const Exit& exit) const {
    x[exit.index] = exit.bound;
    const bool on_a = exit.index < 2;
    const Vec3 pole = on_a ? s_.a().evaluate(x[0], x[1]) : s_.b().evaluate(x[2], x[3]);
    const int other = on_a ? 2 : 0;
    const Vec2 foot = local_foot(on_a ? s_.b() : s_.a(), Vec2(x[other], x[other + 1]), pole);
    x[other] = foot[0];
    x[other + 1] = foot[1];
    const Vec3 q = on_a ? s_.b().evaluate(foot[0], foot[1]) : s_.a().evaluate(foot[0], foot[1]);
    if ((q - pole).norm() > s_.point_tolerance()) return std::nullopt;
    return x;
  }

  // Whether the curve between the states x (at p) and y (at q) meets the plane through the
  // start p0 normal to t within the closure reach of p0.
  bool closes_at(const Vec3& p0, const Vec3& t, const State& x, const State& y, const Vec3& p, const Vec3& q, double h,
                 double sine) const {
    double along = 0.0;
    const double chord_distance = distance_to_segment(p0, p, q, &along);
    if (chord_distance > 0.5 * h) return false;  // another lap entirely
    Constraint c;
    c.normal = t;
    c.origin = p0;
    const std::optional<State> z = s_.correct(x + along * (y - x), c);
    if (!z) return chord_distance <= closure_reach(h, sine);
    const PairFrame g = s_.frame(*z);
    return (0.5 * (g.a.point + g.b.point) - p0).norm() <= closure_reach(h, sine);
  }

  // How close a step must pass its start to close the loop: where the surfaces meet at a small
  // angle the curve is only known to tol / sine across it, and a second lap may run that far
  // from the first.
  double closure_reach(double h, double sine) const {
    const double across = 10.0 * s_.point_tolerance() / std::max(sine, 1e-300);
    return std::min(0.5 * h, 1e-3 * h + across);
  }

  double step_limit(const PairFrame& f, const Vec3& t, double previous) const {
    const double kappa = intersection_curvature(f, t);
    double h = std::min(previous, 0.05 * size_);
    if (kappa > 0.0) {
      const double rho = 1.0 / kappa, delta = o_.chord_tolerance * size_;
      const double chord = delta < rho ? 2.0 * std::sqrt(delta * (2.0 * rho - delta)) : 2.0 * rho;
      const double fit = std::pow(76.8 * s_.fit_target() * rho * rho * rho, 0.25);
      h = std::min({h, chord, o_.max_turn * rho, fit});
    }
    const double kmax = max_principal_curvature(f.a, f.na) + max_principal_curvature(f.b, f.nb);
    if (kmax > 0.0) h = std::min(h, 0.5 * f.sine / kmax);
    return std::max(h, 1e-9 * size_);
  }

  const SurfacePair& s_;
  const SsiOptions& o_;
  double size_;
};

}  // namespace

double intersection_curvature(const PairFrame& f, const Vec3& t) {
  const double c = f.na.dot(f.nb);
  const double s2 = std::max(1.0 - c * c, 1e-16);
  const double ka = normal_curvature(f.a, f.na, t), kb = normal_curvature(f.b, f.nb, t);
  const Vec3 k = ((ka - c * kb) * f.na + (kb - c * ka) * f.nb) / s2;
  return k.norm();
}

Trace trace_branch(const SurfacePair& surfaces, const State& seed) {
  Trace trace;
  if (surfaces.tangential(surfaces.frame(seed))) return trace;
  const Marcher marcher(surfaces);
  HalfTrace forward = marcher.run(seed, 1.0);
  if (forward.closed) {
    trace.states = std::move(forward.states);
    trace.curvature = std::move(forward.curvature);
    trace.closed = true;
    trace.start = trace.end = EndKind::kClosed;
    return trace;
  }
  HalfTrace backward = marcher.run(seed, -1.0);
  trace.states.assign(backward.states.rbegin(), backward.states.rend());
  trace.curvature.assign(backward.curvature.rbegin(), backward.curvature.rend());
  trace.states.insert(trace.states.end(), forward.states.begin() + 1, forward.states.end());
  trace.curvature.insert(trace.curvature.end(), forward.curvature.begin() + 1, forward.curvature.end());
  trace.start = backward.end;
  trace.end = forward.end;
  return trace;
}

}  // namespace brep::ssi
