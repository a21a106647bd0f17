#pragma once
// Exact same-parameter geometry for edges whose pcurves and 3D curve are parametrised
// differently. OCCT requires every pcurve to trace its edge's 3D curve at the same parameter;
// a model does not (an imported circle's 3D curve keeps OCCT's rational parametrisation while
// the cylinder's pcurve runs on the engine's own), and left to OCCT, BRepLib::SameParameter
// re-approximates such pcurves with hundreds of poles of degree 11. Most of these edges have
// an exact form instead: the 3D curve as the exact image of an iso-line (or of any pcurve on a
// plane), and the pcurves on planes as exact preimages of that curve.

#include <map>
#include <optional>
#include <vector>

#include "brep/solid.hpp"

namespace brep::io {

// Whether use `u` of edge `e` runs the way the edge's first use does: twins run in opposite
// directions as the solid's outward orientation traverses them, unless the orientation flags
// of their patches differ.
bool runs_like_first_use(const Solid& solid, const Edge& e, const SegmentUse& u);

struct SameParameterEdge {
  geom::NurbsCurve3 curve;  // oriented like the edge's first use
  // Per use, its pcurve in its own direction: the model's where it already traces `curve`
  // within the tolerance (after an affine change of parameter), else the exact preimage.
  std::map<SegmentUse, geom::NurbsCurve2> pcurves;
};

// For every edge (by index) whose 3D curve, if it has one (`curves[i]`, oriented like the
// edge's first use), strays from the image of one of its pcurves at the same (affinely mapped)
// parameter by more than `tolerance`, the exact same-parameter geometry where there is one;
// edges without it are left out.
std::map<int, SameParameterEdge> same_parameter_edges(const Solid& solid,
                                                      const std::vector<std::optional<geom::NurbsCurve3>>& curves,
                                                      double tolerance);

// A straight pcurve (degree 1, two control points) of S remade to trace c at c's parameters,
// where S maps it onto the conic arc c in another rational quadratic parametrisation: two such
// parametrisations of one arc differ by a linear-fractional map of the parameter on each
// piece between their knots, and a straight pcurve composed with a piecewise
// linear-fractional map is a degree-1 rational curve (control points on the line at the
// pieces' ends, weights chained so that each piece's middle lands where c's does). nullopt
// where the line is not straight or not monotone along c; the caller checks the result (c
// may not be a conic).
std::optional<geom::NurbsCurve2> line_following(const geom::NurbsSurface& s, const geom::NurbsCurve2& line,
                                                const geom::NurbsCurve3& c);

// The largest distance between S(p(t)) and c(t), sampled, with p mapped affinely onto c's
// parameter range.
double parameter_deviation(const geom::NurbsSurface& s, const geom::NurbsCurve2& p, const geom::NurbsCurve3& c);

}  // namespace brep::io
