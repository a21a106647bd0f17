#pragma once
// The initial blends (the smooth-connection seed, section 5) and Filip's Hermite blending
// (eq. 8), the baseline the seed compares against. One bicubic blend per pair of aligned Bezier
// segments B0_i, B1_i of the connection curves; each is stored as three blends along the curves
// (kBlendsPerSegment) and refined across into `spans_v` spans (knot insertion, the shape unchanged), which is the
// subdivision the optimisation needs to have more unknowns than constraints.

#include <array>
#include <vector>

#include "connect/blend_net.hpp"
#include "connect/connection_curves.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct Tension {
  double w1 = 0.5;  // at the connection curve of face 0
  double w2 = 0.5;  // at face 1
};

// S_u cos(phi) + S_v sin(phi) at the curve's point t, (cos phi, sin phi) the unit domain normal
// of the curve's domain image pointing away from the trimmed region (eq. 18-19), with the
// domain scaled to [0, 1]^2 as the seed's surfaces are.
geom::Vec3 outward_derivative(const geom::NurbsSurface& s, const CurveOnBase& c, double t);

// Eq. 9-11: the profile D_i(v) from E0 = C0(mid), E1 = E0 + w1 V0 / 3, E2 = E3 + w2 V1 / 3,
// E3 = C1(mid) (the thirds make the profile's end derivatives w1 V0 and -w2 V1, those of eq.
// 18-19), its offset from the straight base segment, and the blending function alpha(v) with
// alpha1 = w1 sin(theta0), alpha2 = 1 - w2 sin(theta1), theta_k the angle between V_k and the
// base plane of C_k. `bases` are the (deformed) base surfaces.
BlendNet initial_blends(const ConnectionCurves& curves, const std::array<geom::NurbsSurface, 2>& bases,
                        const Tension& tension, int spans_v);

// The Bezier control points of the cubic through values[r] at r / 3, r = 0 .. 3.
std::array<geom::Vec3, 4> cubic_through_thirds(const std::array<geom::Vec3, 4>& values);

// Both faces' outward derivatives at the thirds of every blend, t = j / 9 (kBlendsPerSegment
// blends a segment); every third of them is a G1 point (g1_constraint_parameters). Taken once
// for the boundary tangents and the G1 conditions.
struct BlendThirds {
  std::array<std::vector<geom::Vec3>, 2> derivatives;
};
BlendThirds blend_thirds(const ConnectionCurves& curves, const std::array<geom::NurbsSurface, 2>& bases);
// One face's: outward_derivative at t = j / 9, j = 0 .. 9 segments.
std::vector<geom::Vec3> derivatives_at_thirds(const geom::NurbsSurface& face, const CurveOnBase& curve, int segments);

// The cross-boundary tangent of the blends at each curve as it should be (w1 V0, -w2 V1, eq.
// 18-19), interpolated at the thirds of every blend: rows 1 and rows - 2 of `net` set so that
// the cross derivative is that cubic. The optimisation starts from blends so corrected.
void set_boundary_tangents(BlendNet& net, const BlendThirds& thirds, const Tension& tension);

// Eq. 8 with cubic tangent functions: D0_i(u), D1_i(u) the cubics through w1 V0 and -w2 V1 at
// u = 0, 1/3, 2/3, 1 of each segment; each blend meets the base surfaces G1 at those four
// points, its neighbours only C0.
BlendNet hermite_blends(const ConnectionCurves& curves, const std::array<geom::NurbsSurface, 2>& bases,
                        const Tension& tension, int spans_v);

}  // namespace brep::connect
