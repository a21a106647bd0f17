#include "geom/curve_intersection.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/bounding_box.hpp"
#include "geom/closest_point.hpp"
#include "geom/detail/binomial.hpp"
#include "geom/detail/de_casteljau.hpp"
#include "geom/direction_cone.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

namespace {

using HPoint = NurbsCurve2::HPoint;

// Cones wider than this do not start the coincidence test (pieces that coincide reach it after
// a few splits); Newton iterations per solve.
constexpr double kCoincidenceCone = 0.1;
constexpr int kNewtonIterations = 30;

using Cone = DirectionCone<2>;

struct Piece {
  std::vector<HPoint> h;  // homogeneous Bezier control points
  double t0 = 0.0, t1 = 1.0;
  Box2 box;
  Cone cone;
  int depth = 0;
};

// The tangent's numerator w P' - w' P in Bernstein form (degree 2p - 1; P' for equal weights):
// every tangent direction of the piece is a positive combination of its coefficients.
std::vector<Vec2> tangent_numerator(const std::vector<HPoint>& h) {
  const int p = static_cast<int>(h.size()) - 1;
  std::vector<Vec2> out;
  const bool polynomial = std::all_of(h.begin(), h.end(), [&](const HPoint& x) { return x[2] == h[0][2]; });
  if (polynomial) {
    for (int i = 0; i < p; ++i) out.push_back(p * (h[i + 1].head<2>() - h[i].head<2>()) / h[0][2]);
    return out;
  }
  const int n = 2 * p - 1;
  out.assign(static_cast<std::size_t>(n + 1), Vec2::Zero());
  for (int i = 0; i < p; ++i) {
    const Vec2 dp = p * (h[i + 1].head<2>() - h[i].head<2>());
    const double dw = p * (h[i + 1][2] - h[i][2]);
    for (int j = 0; j <= p; ++j) {
      const double c = detail::binomial(p - 1, i) * detail::binomial(p, j) / detail::binomial(n, i + j);
      out[static_cast<std::size_t>(i + j)] += c * (h[j][2] * dp - dw * h[j].head<2>());
    }
  }
  return out;
}

Cone tangent_cone(const std::vector<HPoint>& h) {
  const std::vector<Vec2> d = tangent_numerator(h);
  return cone_of<2>(d);
}

Piece make_piece(std::vector<HPoint> h, double t0, double t1, int depth) {
  Piece p;
  for (const HPoint& x : h) p.box.extend(Vec2(x.head<2>() / x[2]));
  p.cone = tangent_cone(h);
  p.h = std::move(h);
  p.t0 = t0;
  p.t1 = t1;
  p.depth = depth;
  return p;
}

std::pair<Piece, Piece> split(const Piece& p) {
  const int n = static_cast<int>(p.h.size()) - 1;
  std::vector<HPoint> left(p.h.size()), right(p.h.size());
  detail::de_casteljau_split(p.h.data(), 1, n, 0.5, left.data(), right.data());
  const double mid = 0.5 * (p.t0 + p.t1);
  return {make_piece(std::move(left), p.t0, mid, p.depth + 1), make_piece(std::move(right), mid, p.t1, p.depth + 1)};
}

double width(const Cone& c) { return c.valid ? c.angle : 4.0; }

// Whether q's control polygon lies more than `tol` to one side of the band that holds p (its
// chord's line, widened to reach all of p's control points): then no point of q is within tol
// of p. Boxes cannot tell nearly parallel curves a few tolerances apart (coaxial circles): the
// band can once the pieces are flat, long before they are as small as the gap.
bool fat_line_apart(const Piece& p, const Piece& q, double tol) {
  const Vec2 a = p.h.front().head<2>() / p.h.front()[2];
  const Vec2 d = p.h.back().head<2>() / p.h.back()[2] - a;
  const double length = d.norm();
  if (!(length > 0.0)) return false;
  const Vec2 n(-d.y() / length, d.x() / length);
  double lo = 0.0, hi = 0.0;
  for (const HPoint& h : p.h) {
    const double s = n.dot(Vec2(h.head<2>() / h[2]) - a);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  bool above = true, below = true;
  for (const HPoint& h : q.h) {
    const double s = n.dot(Vec2(h.head<2>() / h[2]) - a);
    above = above && s > hi + tol;
    below = below && s < lo - tol;
  }
  return above || below;
}

std::vector<Piece> pieces_of(const NurbsCurve2& c) {
  std::vector<Piece> out;
  for (BezierPolygon2& b : bezier_polygons(c)) out.push_back(make_piece(std::move(b.points), b.first, b.last, 0));
  return out;
}

class Search {
 public:
  Search(const NurbsCurve2& a, const NurbsCurve2& b, const CurveIntersectionOptions& o) : a_(a), b_(b), o_(o) {
    Box2 all;
    for (const HPoint& h : a.homogeneous_points()) all.extend(Vec2(h.head<2>() / h[2]));
    for (const HPoint& h : b.homogeneous_points()) all.extend(Vec2(h.head<2>() / h[2]));
    scale_ = std::max(all.diagonal(), 1e-300);
    // A thousand tolerances, but no more than a small share of the curves' size: in a part a
    // few thousand tolerances across (3e-3 at 1e-7) the floor took two crossings of a trim
    // circle 1e-3 apart for one and snapped ends across a fiftieth of the part. Never below
    // a few tolerances, where pieces within the tolerance would split without end.
    floor_ = std::max({std::min(kFloorTolerances * o.tolerance, kFloorShare * scale_), kLeastFloor * o.tolerance,
                       1e-12 * scale_});
  }

  CurveIntersections run() {
    std::vector<std::pair<Piece, Piece>> stack;
    const std::vector<Piece> sa = pieces_of(a_), sb = pieces_of(b_);
    for (const Piece& x : sa) {
      for (const Piece& y : sb) {
        if (x.box.overlaps(y.box, o_.tolerance)) stack.emplace_back(x, y);
      }
    }
    int examined = 0;
    while (!stack.empty()) {
      auto [p, q] = std::move(stack.back());
      stack.pop_back();
      if (++examined > o_.max_pairs) {
        if (!o_.report_exhaustion) {
          throw Error(ErrorCode::kNotConverged,
                      fmt::format("curve intersection: more than {} segment pairs, near a({:.9g}) and b({:.9g})",
                                  o_.max_pairs, p.t0, q.t0));
        }
        CurveIntersections out;
        out.exhausted = true;
        return out;
      }
      if (!p.box.overlaps(q.box, o_.tolerance)) continue;
      if (fat_line_apart(p, q, o_.tolerance) || fat_line_apart(q, p, o_.tolerance)) continue;
      if (separated_as_lines(p.cone, q.cone)) {
        // At most one crossing: Newton, else split until it converges or the pieces are tiny.
        if (newton_crossing(p, q)) continue;
      } else if (width(p.cone) < kCoincidenceCone && width(q.cone) < kCoincidenceCone && coincide(p, q)) {
        continue;
      }
      const bool tiny = std::max(p.box.diagonal(), q.box.diagonal()) <= floor_;
      if (tiny || (p.depth >= o_.max_depth && q.depth >= o_.max_depth)) {
        touch(p, q);
        continue;
      }
      const bool split_p = q.depth >= o_.max_depth ||
                           (p.depth < o_.max_depth && p.box.diagonal() >= q.box.diagonal());
      if (split_p) {
        auto [p1, p2] = split(p);
        stack.emplace_back(std::move(p1), q);
        stack.emplace_back(std::move(p2), std::move(q));
      } else {
        auto [q1, q2] = split(q);
        stack.emplace_back(p, std::move(q1));
        stack.emplace_back(std::move(p), std::move(q2));
      }
    }
    return finish();
  }

 private:
  // Newton on a(ta) = b(tb) from the pieces' middles; the crossing is kept when it lies in both
  // pieces. False when Newton did not settle there (the caller splits).
  bool newton_crossing(const Piece& p, const Piece& q) {
    double ta = 0.5 * (p.t0 + p.t1), tb = 0.5 * (q.t0 + q.t1);
    for (int k = 0; k < kNewtonIterations; ++k) {
      Vec2 da[2], db[2];
      a_.derivatives(ta, 1, da);
      b_.derivatives(tb, 1, db);
      const Vec2 f = da[0] - db[0];
      if (f.norm() <= 0.1 * o_.tolerance) {
        // A double root (a touch) converges only to sqrt of the tolerance in its parameters:
        // the pair is split on until touch() finds it by the distance's minimum instead.
        if (sine(da[1], db[1]) < kTouchSine) return false;
        const double slack_a = 1e-12 * (p.t1 - p.t0 + 1.0), slack_b = 1e-12 * (q.t1 - q.t0 + 1.0);
        // A crossing outside the pieces says nothing of theirs: the one they may hold (the cones
        // allow one) is left to their halves (a plane cap's arc missed a torus curve's second
        // crossing 0.1 along it, Newton having gone to the first).
        if (ta < p.t0 - slack_a || ta > p.t1 + slack_a || tb < q.t0 - slack_b || tb > q.t1 + slack_b) return false;
        add_crossing(ta, tb, da[1], db[1]);
        return true;
      }
      Eigen::Matrix2d j;
      j.col(0) = da[1];
      j.col(1) = -db[1];
      if (!(std::abs(j.determinant()) > 0.0)) return false;
      const Vec2 step = j.partialPivLu().solve(f);
      if (!step.allFinite()) return false;  // singular up to rounding: split instead
      ta = std::clamp(ta - step[0], a_.first_param(), a_.last_param());
      tb = std::clamp(tb - step[1], b_.first_param(), b_.last_param());
    }
    return false;
  }

  static double sine(const Vec2& da, const Vec2& db) {
    return std::abs(da.x() * db.y() - da.y() * db.x()) / std::max(da.norm() * db.norm(), 1e-300);
  }

  void add_crossing(double ta, double tb, const Vec2& da, const Vec2& db) {
    const Vec2 pa = a_.evaluate(ta), pb = b_.evaluate(tb);
    crossings_.push_back({{ta, tb, 0.5 * (pa + pb), sine(da, db) < kTangentSine}, (pa - pb).norm()});
  }

  // Whether one piece lies on the other curve (3 samples within the tolerance): an overlap.
  bool coincide(const Piece& p, const Piece& q) {
    // Near a touch short pieces lie within the tolerance of the other curve too: only pieces
    // longer than the touch's reach can make an overlap.
    const double touch_reach = kTouchReach * std::sqrt(o_.tolerance * scale_);
    auto lies_on = [&](const NurbsCurve2& self, double t0, double t1, const NurbsCurve2& other) {
      for (double f : {0.0, 0.5, 1.0}) {
        if (closest_point(other, self.evaluate(t0 + f * (t1 - t0))).distance > o_.tolerance) return false;
      }
      return true;
    };
    if (p.box.diagonal() > touch_reach && lies_on(a_, p.t0, p.t1, b_)) {
      overlaps_a_.emplace_back(p.t0, p.t1);
      return true;
    }
    if (q.box.diagonal() > touch_reach && lies_on(b_, q.t0, q.t1, a_)) {
      overlaps_b_.emplace_back(q.t0, q.t1);
      return true;
    }
    return false;
  }

  // Tiny pieces that still meet: the nearest points (Newton on the distance's gradient), kept
  // as a tangential crossing when within the tolerance.
  void touch(const Piece& p, const Piece& q) {
    double ta = 0.5 * (p.t0 + p.t1), tb = 0.5 * (q.t0 + q.t1);
    for (int k = 0; k < kNewtonIterations; ++k) {
      Vec2 da[3], db[3];
      a_.derivatives(ta, 2, da);
      b_.derivatives(tb, 2, db);
      const Vec2 r = da[0] - db[0];
      const Vec2 g(r.dot(da[1]), -r.dot(db[1]));
      Eigen::Matrix2d h;
      h << da[1].dot(da[1]) + r.dot(da[2]), -da[1].dot(db[1]), -da[1].dot(db[1]), db[1].dot(db[1]) - r.dot(db[2]);
      if (!(std::abs(h.determinant()) > 0.0)) break;
      const Vec2 step = h.partialPivLu().solve(g);
      if (!step.allFinite()) break;  // a Hessian singular up to rounding: keep the last point
      ta = std::clamp(ta - step[0], p.t0, p.t1);
      tb = std::clamp(tb - step[1], q.t0, q.t1);
      if (step.norm() <= 1e-15 * (1.0 + std::abs(ta) + std::abs(tb))) break;
    }
    Vec2 da[2], db[2];
    a_.derivatives(ta, 1, da);
    b_.derivatives(tb, 1, db);
    if ((da[0] - db[0]).norm() <= o_.tolerance) add_crossing(ta, tb, da[1], db[1]);
  }

  // Overlap runs merged and snapped to the curves' ends; crossings merged and outside them.
  CurveIntersections finish() {
    CurveIntersections out;
    // Runs on b become runs on a through the closest points of their ends.
    for (const auto& [t0, t1] : overlaps_b_) {
      overlaps_a_.emplace_back(closest_point(a_, b_.evaluate(t0)).u, closest_point(a_, b_.evaluate(t1)).u);
    }
    for (auto& [t0, t1] : overlaps_a_) {
      if (t0 > t1) std::swap(t0, t1);
    }
    std::sort(overlaps_a_.begin(), overlaps_a_.end());
    std::vector<std::pair<double, double>> runs;
    const double gap = 1e-9 * (a_.last_param() - a_.first_param());
    for (const auto& r : overlaps_a_) {
      if (!runs.empty() && r.first <= runs.back().second + gap) {
        runs.back().second = std::max(runs.back().second, r.second);
      } else {
        runs.push_back(r);
      }
    }
    for (auto [t0, t1] : runs) {
      // A run ends where one of the curves ends: snap to the nearest such place.
      t0 = snap(t0);
      t1 = snap(t1);
      out.overlaps.push_back({t0, t1, closest_point(b_, a_.evaluate(t0)).u, closest_point(b_, a_.evaluate(t1)).u});
    }
    std::sort(crossings_.begin(), crossings_.end(),
              [](const Candidate& x, const Candidate& y) { return x.crossing.ta < y.crossing.ta; });
    // Around a touch the curves stay within the tolerance for sqrt(2 tol R): the leaves there
    // all report it; one is kept, the closest.
    const double touch_reach = kTouchReach * std::sqrt(o_.tolerance * scale_);
    std::vector<Candidate> kept;
    for (const Candidate& c : crossings_) {
      const CurveCrossing& x = c.crossing;
      const bool inside = std::any_of(out.overlaps.begin(), out.overlaps.end(), [&](const CurveOverlap& o) {
        return (x.ta >= o.ta0 - gap && x.ta <= o.ta1 + gap) ||
               (a_.evaluate(o.ta0) - x.point).norm() <= kSnapReach * floor_ ||
               (a_.evaluate(o.ta1) - x.point).norm() <= kSnapReach * floor_;
      });
      if (inside) continue;
      // Compared with every kept one, not only the last: a closed curve meets its own start
      // at its end parameter.
      bool merged = false;
      for (Candidate& k : kept) {
        const double reach = (x.tangent || k.crossing.tangent) ? touch_reach : kSameCrossing * floor_;
        if ((k.crossing.point - x.point).norm() > reach) continue;
        const bool tangent = k.crossing.tangent || x.tangent;
        if (c.gap < k.gap) k = c;
        k.crossing.tangent = tangent;
        merged = true;
        break;
      }
      if (!merged) kept.push_back(c);
    }
    for (const Candidate& c : kept) out.crossings.push_back(c.crossing);
    return out;
  }

  // The parameter on a of the nearest curve end (of a, or of b projected onto a) within the
  // tolerance of a's point at t; t itself when none is that close.
  double snap(double t) const {
    const Vec2 p = a_.evaluate(t);
    double best = t, best_d = std::numeric_limits<double>::infinity();
    const double ends_a[2] = {a_.first_param(), a_.last_param()};
    for (double e : ends_a) {
      const double d = (a_.evaluate(e) - p).norm();
      if (d < best_d) {
        best_d = d;
        best = e;
      }
    }
    for (double e : {b_.first_param(), b_.last_param()}) {
      const Vec2 q = b_.evaluate(e);
      const CurveProjection<2> on_a = closest_point(a_, q);
      if (on_a.distance > o_.tolerance) continue;
      const double d = (q - p).norm();
      if (d < best_d) {
        best_d = d;
        best = on_a.u;
      }
    }
    return best_d <= kSnapReach * floor_ ? best : t;
  }

  // The floor (the size of pieces too small to split on): this many tolerances, at most this
  // share of the curves' size, at least kLeastFloor tolerances.
  static constexpr double kFloorTolerances = 1e3;
  static constexpr double kFloorShare = 1e-4;
  static constexpr double kLeastFloor = 10.0;
  // Sines below this are tangential crossings; crossings within this many floor sizes are one;
  // overlap ends snap to a curve end this many floor sizes away.
  static constexpr double kTangentSine = 1e-6;
  static constexpr double kSameCrossing = 10.0;
  static constexpr double kSnapReach = 100.0;
  // Touches: Newton's crossings with a sine below kTouchSine are left to touch(); candidates
  // within kTouchReach sqrt(tol L) of a touch are that touch.
  static constexpr double kTouchSine = 1e-3;
  static constexpr double kTouchReach = 10.0;

  const NurbsCurve2& a_;
  const NurbsCurve2& b_;
  CurveIntersectionOptions o_;
  double floor_ = 0.0;
  double scale_ = 1.0;  // the diagonal of both curves' boxes
  struct Candidate {
    CurveCrossing crossing;
    double gap = 0.0;  // |a(ta) - b(tb)|
  };
  std::vector<Candidate> crossings_;
  std::vector<std::pair<double, double>> overlaps_a_, overlaps_b_;
};

}  // namespace

CurveIntersections intersect(const NurbsCurve2& a, const NurbsCurve2& b, const CurveIntersectionOptions& options) {
  return Search(a, b, options).run();
}

}  // namespace brep::geom
