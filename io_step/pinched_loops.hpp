#pragma once
// A trim loop may pass through one of its vertices more than once: a Boolean leaves one loop
// where a hole touches a face's boundary at a corner. OCCT's wires must not (BRepCheck calls
// such a face unorientable, and its wire explorer takes the wrong turn there when the file
// is read back): such a loop is exported as several wires that touch at the vertex, OCCT's
// own form for it.

#include <span>
#include <vector>

#include "geom/vec.hpp"

namespace brep::io {

// Where a segment of the loop starts: its vertex and its point in the domain.
struct SegmentStart {
  int vertex = -1;
  geom::Vec2 uv = geom::Vec2::Zero();
};

// The loop (starts[k]: segment k, each segment ending where the next starts, the last where
// the first does) cut into closed loops, each a list of segment indices in the loop's order,
// that pass no vertex twice at one point of the domain. A vertex passed again at another
// point (a closed surface's seam vertex, at both ends of the seam) does not split the loop.
std::vector<std::vector<int>> split_pinched_loop(std::span<const SegmentStart> starts, double parametric_tolerance);

}  // namespace brep::io
