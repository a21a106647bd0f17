#pragma once
// Bounds on the normals of a rational Bezier patch. The numerator of the normal,
//   M = w (Pu x Pv) + w_v (P x Pu) + w_u (Pv x P),   Su x Sv = M / w^3,
// (P the weighted points, w the weight) is itself a Bezier patch of degree (3p-1, 3q-1), or
// Pu x Pv of degree (2p-1, 2q-1) when the weights are equal. Every normal is a positive
// combination of M's coefficients, so the cone around them holds every normal of the patch.
// Where M vanishes along a whole edge (a pole: a degenerate row of control points) the factor
// is divided out so that the cone stays valid up to the pole.

#include <utility>
#include <vector>

#include "geom/bezier_patch.hpp"
#include "geom/direction_cone.hpp"

namespace brep::ssi {

// Invalid where M has a zero or its coefficients span a half-space.
using NormalCone = geom::DirectionCone<3>;

class NormalNumerator {
 public:
  explicit NormalNumerator(const geom::BezierPatch& patch);

  // The halves along u (dir kU) or v at the patch-local parameter `at` in (0, 1).
  std::pair<NormalNumerator, NormalNumerator> split(geom::Direction d, double at) const;
  NormalCone cone() const;

  int degree_u() const { return p_; }
  int degree_v() const { return q_; }
  const std::vector<geom::Vec3>& coefficients() const { return m_; }

 private:
  NormalNumerator(int p, int q, std::vector<geom::Vec3> m) : p_(p), q_(q), m_(std::move(m)) {}
  void divide_vanishing_edges();

  int p_ = 0, q_ = 0;
  std::vector<geom::Vec3> m_;  // (p + 1) x (q + 1), row i along u at i * (q + 1)
};

// Whether the two cones prove that no line is normal to both patches: with normals taken as
// lines (sign ignored), the cones' half-angles sum to less than the angle between their axes.
bool cones_separated(const NormalCone& a, const NormalCone& b);

}  // namespace brep::ssi
