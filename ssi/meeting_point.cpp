#include "ssi/meeting_point.hpp"

#include <cmath>

#include "geom/closest_point.hpp"
#include "ssi/surface_pair.hpp"

namespace brep::ssi {

namespace {

// Rounds of (plane, Newton onto it): each is a Newton step on the third equation, so a few
// suffice from a point that is off by the fit error; the bound stops a point that wanders.
constexpr int kRounds = 30;

// Each round is solved this much tighter than the point tolerance: a point that far off the
// plane lies that far over the sine of a shallow angle away along the curve.
constexpr double kTightening = 1e-5;

// Newton on A = B with the plane `plane_at(x)` gives at the current state as the fourth
// equation, again and again, until a round moves the point by less than the tightened
// point tolerance.
template <class PlaneAt>
std::optional<SsiPoint> solve(const SurfacePair& pair, const SsiPoint& near, PlaneAt plane_at) {
  State x = state_of(near);
  const double tol = kTightening * pair.point_tolerance();
  Vec3 p = pair.a().evaluate(x[0], x[1]);
  for (int round = 0; round < kRounds; ++round) {
    const std::optional<Constraint> c = plane_at(x);
    if (!c) return std::nullopt;
    const std::optional<State> next = pair.correct(x, *c, tol);
    if (!next) return std::nullopt;
    x = *next;
    const Vec3 q = pair.a().evaluate(x[0], x[1]);
    const double moved = (q - p).norm();
    p = q;
    if (round > 0 && moved <= tol) return pair.point(x);
  }
  return std::nullopt;
}

std::optional<Constraint> plane(const Vec3& normal, const Vec3& origin) {
  const double length = normal.norm();
  if (!(length > 0.0) || !origin.allFinite()) return std::nullopt;
  Constraint c;
  c.kind = Constraint::Kind::kPlane;
  c.normal = normal / length;
  c.origin = origin;
  return c;
}

}  // namespace

std::optional<SsiPoint> meet_surface(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                     const geom::NurbsSurface& c, const SsiPoint& near, const SsiOptions& options) {
  const SurfacePair pair(a, b, options);
  const geom::SurfaceProjection start = geom::closest_point(c, near.point);
  Vec2 foot(start.u, start.v);
  return solve(pair, near, [&](const State& x) {
    foot = local_foot(c, foot, a.evaluate(x[0], x[1]));
    return plane(c.normal(foot[0], foot[1]), c.evaluate(foot[0], foot[1]));
  });
}

std::optional<SsiPoint> meet_curve_on_a(const geom::NurbsSurface& a, const geom::NurbsSurface& b,
                                        const geom::NurbsCurve2& on_a, const SsiPoint& near,
                                        const SsiOptions& options) {
  const SurfacePair pair(a, b, options);
  // The plane through the curve's image E(s) that holds E' and A's normal: near E it cuts A
  // along E, so that on it is on the curve, to first order.
  return solve(pair, near, [&](const State& x) {
    const double s = geom::closest_point(on_a, Vec2(x.head<2>())).u;
    const Vec2 uv = on_a.evaluate(s), duv = on_a.derivative(s, 1);
    const geom::SurfaceD1 d = a.evaluate_d1(uv[0], uv[1]);
    return plane(a.normal(uv[0], uv[1]).cross(d.du * duv[0] + d.dv * duv[1]), d.point);
  });
}

}  // namespace brep::ssi
