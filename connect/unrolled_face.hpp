#pragma once
// Faces closed on themselves in u (a cylinder's wall, the seed's elliptic cylinders): a
// connection loop that runs around such a face crosses its seam, and its domain polygon does
// not close in the domain but one period along. The face is unrolled: two copies of it side by
// side in u, so that every loop that winds once around lies inside the unrolled domain and the
// construction runs unchanged on it. The deformation keeps the copies alike (the unknowns of
// the second copy are the first's) and C1 where they meet (the seam), and the deformed face is
// the first copy again.

#include <vector>

#include <Eigen/SparseCore>

#include "connect/base_face.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

// Whether the surface's first and last columns of control points coincide within `tol` times
// the net's size (and their weights agree).
bool closed_in_u(const geom::NurbsSurface& s, double tol);

// Two copies of a surface closed in u, the second one period (last_u - first_u) along; the
// copies meet at a knot of full multiplicity. Throws brep::Error when the surface is not closed
// in u (closed_in_u with `tol`).
geom::NurbsSurface unrolled(const geom::NurbsSurface& s, double tol);

// The face on its unrolled surface, its polygon moved by whole periods to start in the first
// copy. Throws brep::Error when the surface is not closed in u or period_u is not its u range.
BaseFace unrolled_face(const BaseFace& face, double tol);

// The first copy of an unrolled surface.
geom::NurbsSurface first_copy(const geom::NurbsSurface& unrolled);

// Knots to insert into an unrolled surface in u so that both copies get them (each knot and
// its twin one period away), for refining it without making the copies differ.
std::vector<double> twin_knots(const geom::NurbsSurface& unrolled, double period, const std::vector<double>& knots);

// The displacements an unrolled surface's control points can take and stay one closed face, C1
// across its seam: full = map * free. The free ones are the first copy's columns but the seam's
// (and but those at its own knots of full multiplicity, which follow their neighbours as
// knot_continuity.hpp has it); the second copy repeats them; the seam column (the ends and
// where the copies meet) follows from its two neighbours, so that the one-sided u derivatives
// there stay as they are (equal for a face C1 across its seam), row by row with the weights
// fixed. Control points are numbered i * count_v + j.
Eigen::SparseMatrix<double> unrolled_map(const geom::NurbsSurface& unrolled);

}  // namespace brep::connect
