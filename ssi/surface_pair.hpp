#pragma once
// The two surfaces being intersected with the model size and the options: the evaluation
// context shared by seeding, marching and fitting. A state x = (ua, va, ub, vb) names a point
// on each surface; the corrector moves it onto the intersection.

#include <algorithm>
#include <optional>

#include <Eigen/Core>

#include "geom/nurbs_surface.hpp"
#include "geom/segment_distance.hpp"
#include "ssi/ssi.hpp"

namespace brep::ssi {

using State = Eigen::Vector4d;

// The extra (fourth) equation that picks one point of the intersection curve.
struct Constraint {
  enum class Kind { kPlane, kParameter } kind = Kind::kPlane;
  Vec3 normal = Vec3::Zero(), origin = Vec3::Zero();  // kPlane: normal . (A(ua, va) - origin) = 0
  int index = 0;                                       // kParameter: x[index] = value
  double value = 0.0;
};

// Surface quantities at one state, with both surfaces' first and second derivatives.
struct PairFrame {
  geom::SurfaceD2 a, b;
  Vec3 na, nb;        // unit normals
  Vec3 tangent;       // unit na x nb (zero where the normals are parallel)
  double sine = 0.0;  // |na x nb|
};

class SurfacePair {
 public:
  SurfacePair(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const SsiOptions& options);

  const geom::NurbsSurface& a() const { return a_; }
  const geom::NurbsSurface& b() const { return b_; }
  const SsiOptions& options() const { return options_; }
  double size() const { return size_; }
  // The options' fractions of the size, but never finer than the rounding of coordinates as
  // large as the surfaces' (a part a few units across two million units from the origin: its
  // coordinates keep no more than about 5e-10, and Newton and the fit had chased 3e-10).
  double point_tolerance() const { return std::max(options_.point_tolerance * size_, point_floor_); }
  double fit_target() const { return std::max(options_.fit_tolerance * size_, fit_floor_); }
  // The domain box [first_u, last_u] x ... of both surfaces, as two corners of the state.
  const State& low() const { return low_; }
  const State& high() const { return high_; }
  bool inside(const State& x, double slack = 0.0) const;
  // Slot k of the state (0, 1: A's u, v; 2, 3: B's) is periodic: the surface closes on itself
  // across that parameter's ends (a seam); period() is then the domain's length, else 0.
  double period(int k) const { return period_[k]; }
  // The edge where slot k is at its low (high) bound collapses to a point (a pole).
  bool degenerate(int k, bool high) const { return degenerate_[k][high ? 1 : 0]; }
  // Whether x lies on a pole of either surface; on_pole(x, k): on the pole where slot k is at
  // its bound (the other parameter of that surface, slot k ^ 1, is then anything).
  bool on_pole(const State& x) const;
  bool on_pole(const State& x, int k) const;
  State clamped(const State& x) const;
  // B's foot point of p from local_foot's `foot`, searched on from there, and from the seam's
  // other copy too (local_foot stops on a seam that p lies just across), the nearer one.
  Vec2 foot_across_b_seam(Vec2 foot, const Vec3& p) const;
  // x with each periodic parameter on the seam moved to the seam's other copy where that is
  // nearer `near` (a point corrected next to its neighbours keeps their side of the seam).
  State copy_near(State x, const State& near) const;

  // Newton from x0 onto A = B and the constraint, to `tolerance` (model units; 0: a tenth of
  // the point tolerance); nullopt when it does not converge within max_newton iterations (or
  // leaves the domains by more than the slack of one step).
  std::optional<State> correct(const State& x0, const Constraint& c, double tolerance = 0.0) const;
  PairFrame frame(const State& x) const;
  // Whether the surfaces are tangent at f as far as the point tolerance can tell.
  bool tangential(const PairFrame& f) const;
  SsiPoint point(const State& x) const;
  // Rates d(ua, va)/ds and d(ub, vb)/ds of arc length s along the 3D direction t.
  State parameter_rates(const PairFrame& f, const Vec3& t) const;

 private:
  const geom::NurbsSurface& a_;
  const geom::NurbsSurface& b_;
  SsiOptions options_;
  double size_ = 0.0;
  double point_floor_ = 0.0, fit_floor_ = 0.0;  // roundings of the largest coordinate
  State low_, high_;
  double period_[4] = {0.0, 0.0, 0.0, 0.0};
  bool degenerate_[4][2] = {};
};

// The foot point of p on the surface near uv: Gauss-Newton on |S(u, v) - p|, kept in the
// domain; a local inversion for points already near the surface.
Vec2 local_foot(const geom::NurbsSurface& s, Vec2 uv, const Vec3& p, int iterations = 30);

// The largest absolute principal curvature of the surface at s (unit normal n); zero where
// the surface is degenerate.
double max_principal_curvature(const geom::SurfaceD2& s, const Vec3& n);

// The state of a point (its parameters on both surfaces).
inline State state_of(const SsiPoint& p) { return State(p.uv_a[0], p.uv_a[1], p.uv_b[0], p.uv_b[1]); }

using geom::distance_to_segment;

// Rates (du, dv) on a surface for the 3D direction t in its tangent plane.
Vec2 surface_rates(const Vec3& su, const Vec3& sv, const Vec3& t);

}  // namespace brep::ssi
