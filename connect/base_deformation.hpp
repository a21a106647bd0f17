#pragma once
// Deforming a base surface so that it holds its connection curve (the smooth-connection seed,
// section 4, after Celniker and Welch): the error functional 1/2 int |C(t) - S(c(t))|^2 dt, c
// the curve's domain image, is least where its gradient with respect to the control points
// vanishes: linear conditions B Q = b. Among the surfaces meeting them, the one whose
// displacement has the least thin-plate energy (section 8), taken as the limit of the energy
// plus the conditions as a heavy penalty: where the curve hardly sees a combination of control
// points the energy decides it instead of a fit to rounding errors. Where the surface's net is too
// coarse for the curve to lie on it within the tolerance, the spans the curve crosses are
// refined by knot insertion (shape unchanged) and the deformation is done again.
//
// The deformation is confined: only control points near the curve move (a margin of a few of
// the curve's segments), and none whose support meets a held curve (the face's other trims), so that
// the face still meets its neighbours where it did. Where held points keep the curve off the face,
// their supports are split too until they no longer reach it.

#include <vector>

#include "connect/thin_plate.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct DeformationOptions {
  EnergyWeights weights;
  double tolerance = 1e-7;   // the largest distance left between the curve and the surface
  int max_refinements = 8;   // rounds of knot insertion
  int samples_per_span = 24;  // points per unit of curve parameter, for measuring the gap
  // Knot spans beyond those the curve crosses over which the deformation may spread (taking up
  // the displacement smoothly), spans of the surface split to the curve's scale (none the curve
  // crosses wider than four of its segments there); the control points beyond stay where they
  // are.
  int margin = 1;
  // > 0: the surface is unrolled (unrolled_face.hpp), two copies of a face closed in u each this
  // long; they deform alike, stay C1 where they meet, and are refined alike.
  double period_u = 0.0;
  // Curves in the surface's domain (the face's other trims) that must stay exactly where they
  // are: every control point whose support meets them is held.
  std::vector<geom::NurbsCurve2> held = {};
};

struct DeformedBase {
  geom::NurbsSurface surface;
  double gap = 0.0;            // max |C(t) - S(c(t))| at the samples
  double displacement = 0.0;   // max distance of the deformed surface from the original (dense grid)
  double energy = 0.0;         // thin-plate energy of the displacement
  double held_displacement = 0.0;  // max distance the held curves moved (samples; 0 up to rounding)
  int refinements = 0;
  bool deformed = true;        // false: the face as given (connect_faces found it held its curve)
};

// `curve` and `domain_curve` share their parameter. Throws brep::Error when the constraints
// cannot be solved; a gap above the tolerance after every refinement is reported, not thrown.
DeformedBase deform_to_contain(const geom::NurbsSurface& surface, const geom::NurbsCurve3& curve,
                               const geom::NurbsCurve2& domain_curve, const DeformationOptions& options);

}  // namespace brep::connect
