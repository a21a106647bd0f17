#pragma once
// A surface's interior knots of full multiplicity (its degree) in one direction: a rational
// circle's quarter points, the seam where an unrolled face's copies meet. Across such a knot the
// surface is only as smooth as the control points at it and beside it make it: the one-sided
// derivatives there are p / h_r (w_c+1 / w_c) (P_c+1 - P_c) and p / h_l (w_c-1 / w_c)
// (P_c - P_c-1). Moving P_c with its neighbours, d_c = a d_c+1 + b d_c-1 (a + b = 1, weights
// fixed), keeps their difference as it was: zero for a surface C1 there, which a deformation
// that moved P_c on its own would crease.

#include <vector>

#include <Eigen/SparseCore>

#include "geom/nurbs_surface.hpp"

namespace brep::connect {

// The shares a and b of P_c's neighbours along `d` (c the index along d, j the other index).
struct Following {
  double next = 0.0, previous = 0.0;
};
Following following(const geom::NurbsSurface& s, geom::Direction d, int c, int j);

// Indices along `d` of the control points at interior knots of full multiplicity (none for
// degree 1, whose every knot is one).
std::vector<int> full_multiplicity_points(const geom::NurbsSurface& s, geom::Direction d);

// Displacements of every control point (i * count_v + j) from those of the free ones: the
// points at full-multiplicity knots of either direction follow their neighbours (at a crossing
// of two such knots, the neighbours' own shares in v). Free points are numbered row by row over
// the rows and columns that hold no follower, `rows` x `columns` of them.
struct KnotContinuityMap {
  Eigen::SparseMatrix<double> map;
  int rows = 0, columns = 0;
  bool empty() const { return map.rows() == map.cols(); }
};
KnotContinuityMap knot_continuity_map(const geom::NurbsSurface& s);

}  // namespace brep::connect
