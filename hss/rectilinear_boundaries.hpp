#pragma once
// The boundaries of the regions of a labelled grid: for every label, the closed loops around
// the cells it owns, as straight runs each with the one label beyond it. The regions of the
// levels of a hierarchical spline surface are such cells (the rectangles' sides cut the domain
// into a grid), and a run is a trim segment shared with the patch on its other side.

#include <vector>

namespace brep::hss {

// A straight piece of a boundary from grid vertex (x0, y0) to (x1, y1) (vertex (x, y) is the
// corner of cells (x - 1 .. x, y - 1 .. y)); `beyond` owns the cells on its right, -1 outside
// the grid. The label's own cells are on its left: outer loops run counter-clockwise.
struct BoundaryRun {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int beyond = -1;
};

using BoundaryLoop = std::vector<BoundaryRun>;

// `owner` holds nx * ny labels in [0, labels), cell (a, b) at a * ny + b. Returns, per label,
// its loops; where two loops of a label touch at a corner they stay apart. Throws brep::Error
// on a label out of range or a wrong count.
std::vector<std::vector<BoundaryLoop>> boundary_loops(int nx, int ny, const std::vector<int>& owner, int labels);

}  // namespace brep::hss
