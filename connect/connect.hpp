#pragma once
// The smooth connection of two trimmed NURBS surfaces (Zhang and Cheng), end to end: aligned
// connection curves, base surfaces deformed to hold them, initial blends with tension control,
// continuity constraints and thin-plate optimisation, the result as one composite bicubic NURBS
// surface plus the two deformed base surfaces, with its quality measured.

#include <array>
#include <string>
#include <vector>

#include "brep/solid.hpp"
#include "connect/base_deformation.hpp"
#include "connect/blend_net.hpp"
#include "connect/blend_optimization.hpp"
#include "connect/connection_curves.hpp"
#include "connect/initial_blends.hpp"
#include "connect/quality.hpp"

namespace brep::connect {

enum class BlendMethod {
  kOptimized,  // the seed's method
  kHermite,    // Filip's Hermite blending (eq. 8), the baseline
};

// When the base faces are deformed (step 2). The seed deforms them always, because its
// connection curves interpolate the trimming polygons' images and leave the faces between
// them. Each curve is trued up to its face afterwards (curve_fit_to_face), and where that fit
// already lies on the face as given within the gap tolerance, deforming it first only moves the
// face (by 1e-5 on the example) for no better contact.
enum class FaceDeformation {
  kWhereNeeded,  // only a face whose curve, fitted to it as given, misses it by more than the tolerance
  kAlways,       // the seed's
};

struct ConnectOptions {
  Tension tension;          // each in (0, 1]
  double eps = 0.0;         // the alignment distance; 0: 1/48 of the shorter connection curve
  EnergyWeights weights;
  int spans_v = 4;          // spans of every blend across, >= 1
  double gap_tolerance = 1e-7;  // relative to the model's size: how closely the bases hold the curves
  BlendMethod method = BlendMethod::kOptimized;
  EnergyTarget target = EnergyTarget::kShape;
  FaceDeformation deformation = FaceDeformation::kWhereNeeded;
};

// Wall seconds of each step of connect_faces.
struct StepTimes {
  double curves = 0.0;        // connection curves, aligned
  double fitting = 0.0;  // each curve fitted to its face (the face deformed first where needed) and the face's
                         // derivatives taken, and the optimisation's system set up (in parallel)
  double blends = 0.0;        // initial blends, moved onto the trued curves
  double optimisation = 0.0;  // continuity constraints and thin-plate optimisation solved (0 for Hermite)
  double quality = 0.0;       // measure_connection
};

struct Connection {
  ConnectionCurves curves;
  std::array<DeformedBase, 2> bases;
  BlendNet net;
  geom::NurbsSurface surface;  // net.surface(): u around the curves over [0, pieces], v from face 0 to face 1
  ConnectionQuality quality;
  double displacement_energy = 0.0;  // of the optimisation (0 for Hermite)
  int unknowns = 0, constraints = 0;
  // The shape-control guideline of section 7 (w1 D0 + w2 D1 <= 3 Hs) when broken, else empty.
  std::string warning;
  StepTimes times;
};

// The alignment distance connect_faces takes when ConnectOptions::eps is 0: 1/48 of the shorter
// of the two trim polygons' images on their faces.
double default_alignment_distance(const BaseFace& a, const BaseFace& b);

// Throws brep::Error (naming face 0 or 1 where it is one face's fault) for bad polygons, tension
// outside (0, 1], faces that cannot be connected, or constraints that cannot be met.
Connection connect_faces(const BaseFace& a, const BaseFace& b, const ConnectOptions& options = {});

// The result as an open shell: the two deformed base faces trimmed at the connection curves
// (the rest of each face's trims kept) and the connection surface, linked at the curves.
// `a_patch` and `b_patch` are the faces the BaseFaces came from, `a_loop`, `b_loop` the loops
// replaced by the connection curves. On a closed face whose curve runs around it, the face is
// kept between the curve and the replaced loop's other end (end_paths), or the domain's end in v
// where that loop has none.
Solid connection_shell(const Connection& c, const TrimmedPatch& a_patch, int a_loop, const TrimmedPatch& b_patch,
                       int b_loop, double tolerance);

}  // namespace brep::connect
