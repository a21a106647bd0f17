#pragma once
// The intersection curves of two patches: the SSI branches of their untrimmed surfaces cut
// down to the parts that lie inside both trimmed regions.

#include <optional>
#include <string>
#include <vector>

#include "base/budget.hpp"
#include "brep/trimmed_patch.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep::boolean {

// One piece of an intersection branch inside both trimmed regions; curve, on_a and on_b share
// one parameter.
struct CutCurve {
  geom::NurbsCurve3 curve;
  geom::NurbsCurve2 on_a, on_b;
  bool closed = false;  // a loop, touching no trim it crosses
  // The piece runs along a trim of that patch (a seam, an edge) rather than through its
  // region: it splits the other patch only, and is an edge of this one already.
  bool along_a = false, along_b = false;
};

struct PatchCuts {
  std::vector<CutCurve> cuts;
  int branches = 0;  // SSI branches before cutting
  // Where the surfaces are parallel at a distance between the tolerance and kOffsetReach of
  // it: that distance (neither one face nor two at this tolerance); where a branch runs along
  // a trim about the tolerance apart (neither on it nor off it): the tolerance; else 0.
  double ambiguous_offset = 0.0;
  // A branch that could not be fitted within the vertex reach at this tolerance: why.
  std::optional<std::string> unfitted;
};

// Ends of cut curves and trims within this many linear tolerances are one vertex.
inline constexpr double kVertexReach = 3.0;
// Parallel surfaces more than this many linear tolerances apart are two faces, nearer than one
// they are one; in between the Boolean needs a larger tolerance.
inline constexpr double kOffsetReach = 4.0;

// The surface of the face across each trim of a patch, [loop][segment]: where the trim is an
// edge shared with another patch; null elsewhere (a seam, an unlinked trim).
using TrimNeighbours = std::vector<std::vector<const geom::NurbsSurface*>>;

// `tol`: linear tolerance (model units); `fit`: how close the fitted curves keep to the
// surfaces, as a fraction of the pair's size (BooleanOptions::fit_tolerance). The neighbours,
// where given, place the ends of the cuts on the trims as the common points of three
// surfaces; else on the trims' own images.
PatchCuts cut_curves(const TrimmedPatch& a, const TrimmedPatch& b, double tol, double fit, const Budget& budget = {},
                     const TrimNeighbours* across_a = nullptr, const TrimNeighbours* across_b = nullptr);

}  // namespace brep::boolean
