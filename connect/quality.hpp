#pragma once
// How well a connection surface connects (one function for the tests, the CLI and the
// benchmarks): the gap and the normals' angle across both connection curves, at the G1
// constraint points and densely between them; the continuity between neighbouring blends; the
// shape's thin-plate energy.

#include <array>
#include <vector>

#include "connect/blend_net.hpp"
#include "connect/connection_curves.hpp"
#include "connect/thin_plate.hpp"

namespace brep::connect {

struct ConnectionQuality {
  double g0_max = 0.0;                  // model units: blend boundary to base surface
  double g0_rms = 0.0;
  double g1_constraint_degrees = 0.0;   // normals' angle at the blend boundaries on the curves
  double g1_max_degrees = 0.0;          // the same at `samples` points per blend
  double interior_c1 = 0.0;             // max |(Q3 - Q2) - (Q1' - Q0')| over blend boundaries
  double interior_g1_degrees = 0.0;     // normals' angle across blend boundaries
  double energy = 0.0;                  // shape_energy
};

// Points per blend at which measure_connection takes the gap and the normals' angle along the
// curves (curve_fit_to_face fits the curves to the faces at the same points).
constexpr int kSamplesPerBlend = 16;

// A connection curve's domain points at `samples` points of every blend, where the quality
// takes the contact and curve_fit_to_face fits the curve: blend i is third i % 3 of segment
// i / 3, point k at k / samples of it (k = 0 the blend's start, a G1 point). Throws brep::Error
// when samples < 1 or the domain curve's pieces are not the segments (domain_samples).
class BlendSamples {
 public:
  BlendSamples(const CurveOnBase& curve, int segments, int samples);
  int samples() const { return samples_; }
  geom::Vec2 at(int blend, int k) const {
    return domain_.point(blend / kBlendsPerSegment, (blend % kBlendsPerSegment) * samples_ + k);
  }

 private:
  static std::vector<double> local_parameters(int samples);
  int samples_;
  geom::PieceSamples<2> domain_;
};

// `bases`: the (deformed) base surfaces the curves lie on. Throws brep::Error when the net does
// not have kBlendsPerSegment blends a segment of the curves.
ConnectionQuality measure_connection(const BlendNet& net, const ConnectionCurves& curves,
                                     const std::array<geom::NurbsSurface, 2>& bases, const EnergyWeights& weights,
                                     int samples = kSamplesPerBlend);

// The same contact figures for any connection surface, however it was made (OCCT's lofts and
// fillings in bench/, the engine's for comparison): `samples` points of every segment of both
// connection curves, taken on the base surfaces (where the curves' domain images map) and
// projected onto the connection surface (pieces[i] for segment i when there is one piece per
// segment, else the nearest piece): the gap, and the angle between the two surfaces' normals
// there.
struct Contact {
  double g0_max = 0.0, g0_rms = 0.0;
  double g1_max_degrees = 0.0;
  double g1_median_degrees = 0.0;
};
Contact measure_contact(const std::vector<geom::NurbsSurface>& pieces, const ConnectionCurves& curves,
                        const std::array<geom::NurbsSurface, 2>& bases, int samples = 4);

}  // namespace brep::connect
