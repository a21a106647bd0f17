#pragma once
// Surface pairs at a nearly constant distance from each other where they face: one surface
// (concentric spheres a tenth of a tolerance apart, a short cylinder's wall on a long one's),
// or offsets that never meet (coaxial cylinders ten tolerances apart). The general search
// cannot tell either from a tangency: it subdivides both down to the tolerance all over, so
// they are recognised first.
//
// Recognised by sampling, as the coincidence of different nets must be: a grid of points on
// every knot span of one surface, each with its foot on the other.

#include "geom/bounding_box.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::ssi {

enum class OffsetKind {
  kGeneral,     // not an offset pair: the general search decides
  kCoincident,  // one (or each) lies within the coincidence distance of the other everywhere
  kApart,       // one lies at a nearly constant distance beyond the apart distance: no intersection
  kAmbiguous,   // at a nearly constant distance near or between the two: neither one surface nor two
};

struct OffsetPair {
  OffsetKind kind = OffsetKind::kGeneral;
  double distance = 0.0;  // the sampled distance that decided an offset kind
  // kCoincident: which surfaces lie wholly on the other (neither: each lies on the other in
  // part of its domain, coaxial cylinders overlapping in height), and the box of their feet
  // there (the part of the other's domain they cover).
  bool a_on_b = false, b_on_a = false;
  geom::Box2 feet_on_a, feet_on_b;
};

// `coincidence` <= `apart` (model units); `model_size` bounds what counts as near (a pair whose
// samples are farther than a small fraction of it is general: the search separates it fast).
OffsetPair classify_offset(const geom::NurbsSurface& a, const geom::NurbsSurface& b, double coincidence,
                           double apart, double model_size);

}  // namespace brep::ssi
