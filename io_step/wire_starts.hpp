#pragma once
// Where each wire of an exported face starts, for OCCT's sake. BRepCheck_Face nests a face's
// wires by classifying one point of each wire against each other wire alone: the middle (in
// parameter) of its first edge that is not tiny. OCCT's exact 2D classifier calls a point ON a
// wire when it lies within about 1e-5 (in the face's parameters) of a C0 break of that wire's
// pcurves: a knot of full multiplicity, such as the quarter points of a rational circle, or an
// edge's end. Two concentric circles a few tolerances apart whose seams are on one ray put
// each circle's middle next to the other's break, and BRepCheck calls the ring's wires
// mis-nested (InvalidImbricationOfWires); OCCT's STEP reader then flips one of them. The
// remedy is topological and changes no geometry: start the wire at another edge whose middle is
// clear of every other wire's breaks, or, where no edge's is (a wire of one closed edge), cut
// the first edge in two so that the first piece's middle is clear.

#include <cstddef>
#include <optional>
#include <vector>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::io {

// How far (in the face's parameters) a wire's probe point must stay from another wire's
// breaks: ten times the distance at which OCCT's classifier was seen to call it ON.
inline constexpr double kNestingProbeClearance = 1e-4;

// One wire as written: its trims in the order and direction it runs them. cuts[k]: fractions of
// trim k's parameter range (in its direction, ascending, inside (0, 1)) where its edge is
// already cut into pieces.
struct WireTrims {
  std::vector<const geom::NurbsCurve2*> trims;
  std::vector<std::vector<double>> cuts;
};

struct WireStart {
  std::size_t first = 0;      // the trim the wire starts with
  std::optional<double> cut;  // a fraction of that trim at which its edge is to be cut
};

// A start for each wire of one face on `surface`. `linear`: the length below which OCCT takes
// an edge for tiny and probes the next one (Precision::Confusion). A face of one wire, or a
// wire for which nothing clear is found, starts where it did (first 0, no cut).
std::vector<WireStart> wire_starts(const geom::NurbsSurface& surface, const std::vector<WireTrims>& wires, double linear,
                                   double clearance = kNestingProbeClearance);

}  // namespace brep::io
