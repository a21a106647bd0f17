#pragma once
// Continuity constraints and shape optimisation of the blends (the smooth-connection seed,
// sections 6 and 8). The outer rows of the net are the connection curves themselves (eq. 16-17
// hold by construction, neighbours share their boundary column: eq. 12); the unknowns are the
// inner rows. Constraints: interior C1 across every blend boundary, row by row (eq. 13), and
// exterior G1 at every blend boundary on both curves (eq. 18-19: the cross derivative equals
// w1 V0, respectively -w2 V1, the base surface's derivative away from its trimmed region),
// at the images of each segment's boundary control points, u = 0, 1/3, 2/3 of every segment:
// the first columns of its three blends (kBlendsPerSegment), which gives the unknowns to meet
// them and C1 at once. The net that meets them with the least thin-plate energy of its
// displacement from the initial blends.

#include <array>
#include <memory>
#include <vector>

#include "connect/blend_net.hpp"
#include "connect/connection_curves.hpp"
#include "connect/initial_blends.hpp"
#include "connect/thin_plate.hpp"

namespace brep::connect {

// What the optimisation minimises. kDisplacement is the seed's (eq. 20-24): the thin-plate
// energy of the change from the initial blends. kShape minimises the bending and stretching of
// the connection surface itself, with the spring term still tying it to the initial blends: a
// smoother surface where the initial blends are far from smooth (their alpha(v) makes an S in
// the profile when V lies in the base plane).
enum class EnergyTarget { kDisplacement, kShape };

struct OptimizedBlends {
  BlendNet net;
  double energy = 0.0;     // of the displacement from the initial blends
  int unknowns = 0;        // control points moved (per coordinate)
  int constraints = 0;
  double residual = 0.0;   // max constraint residual
};

// The curve parameters of the exterior G1 constraints: i, i + 1/3, i + 2/3 of every segment i
// (the images of its blend's boundary control points). The deformation holds the curves'
// tangents exactly there too, so that G1 is exact at them.
std::vector<double> g1_constraint_parameters(int segments);

// The spring on the rows next to the curves, relative to the energy's mean diagonal: strong
// enough to keep G1 between the corners near the interpolated tangents (the faces' cross
// tangents through four points per blend; the energy alone bends them away between the G1
// points, 0.08 degrees on the example against 0.0006 with it), weak enough that the constraints
// stay well conditioned (1e3 costs a factor 10 in the G1 and C1 residuals).
constexpr double kCrossTangentHold = 100.0;

// The optimisation's system before any geometry. The constraints are solved by construction
// (the null-space method): blend j's first column is fixed by G1 next to the curves and follows
// its neighbours (C1) between, C1 then fixes its second column next to the curves, and the rest
// of its second and third columns are free. Every blend's points are then the same linear map
// of its own free unknowns and its neighbours', the energy one local matrix added around the
// ring, and its factor a band (the ring folded, folded_ring.hpp). It depends only on the number
// of segments, the spans across, the weights and the target, so that connect_faces sets it up
// while the curves are fitted to the faces. Throws brep::Error when the energy is singular there.
class BlendSystem {
 public:
  // `hold_factor`: the spring on the rows next to the curves, times the energy's mean diagonal.
  BlendSystem(int segments, int spans_v, const EnergyWeights& weights, EnergyTarget target,
              double hold_factor = kCrossTangentHold);
  ~BlendSystem();
  BlendSystem(BlendSystem&&) noexcept;
  BlendSystem& operator=(BlendSystem&&) noexcept;  // a moved-from one is not to be used

  int pieces() const;
  int spans_v() const;

  // `initial` from initial_blends on the curves and bases, with as many segments and spans as
  // the system. Every constraint is checked on the result. Throws brep::Error when one is not met
  // (naming it) or the sizes differ.
  OptimizedBlends optimize(const BlendNet& initial, const ConnectionCurves& curves,
                           const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension) const;
  // The same given the faces' derivatives at the blends' thirds (blend_thirds).
  OptimizedBlends optimize(const BlendNet& initial, const BlendThirds& thirds, const Tension& tension) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The system set up and used once.
OptimizedBlends optimize_blends(const BlendNet& initial, const ConnectionCurves& curves,
                                const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension,
                                const EnergyWeights& weights, EnergyTarget target = EnergyTarget::kDisplacement);

// 1/2 sum over the blends of the energy of their own shape (each on [0, 1]^2), the measure the
// smoother of two connection surfaces has less of; the spring term is left out (it depends on
// where the origin is).
double shape_energy(const BlendNet& net, const EnergyWeights& weights);

}  // namespace brep::connect
