#pragma once
// Validity of a solid: every defect found, each with the patch, loop and segment it is in.

#include <string>
#include <vector>

#include "base/tolerance.hpp"
#include "brep/solid.hpp"

namespace brep {

enum class DefectKind {
  kLoopNotClosed,         // consecutive segments do not meet (in 3D) within tolerance
  kTrimOutsideDomain,     // a trim curve leaves the surface's parameter rectangle
  kCrossingLoops,         // two loops of one patch cross, or nest against the handedness rule
  kUnlinkedSegment,       // a segment with no edge
  kUnmatchedEdge,         // a non-degenerate edge with one use: the shell is open there
  kOvercrowdedEdge,       // an edge with more than two uses: not a 2-manifold
  kTwinsApart,            // the uses of an edge are farther apart than tolerance
  kInconsistentOrientation,  // the uses of an edge run the same way (a flipped face)
  kDegenerateNotPoint,    // an edge marked degenerate whose image is not a point
  kMisnestedShells,       // a solid of several shells with more (or less) than one outer shell
};

struct Defect {
  DefectKind kind;
  int patch = -1;
  int loop = -1;
  int segment = -1;
  std::string message;  // says what is wrong and where, for people
};

std::string_view to_string(DefectKind kind);

// All defects of the solid; empty when it is valid.
std::vector<Defect> check(const Solid& solid, const Tolerance& tol = {});

}  // namespace brep
