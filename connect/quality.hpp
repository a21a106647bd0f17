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

// `bases`: the (deformed) base surfaces the curves lie on.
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
