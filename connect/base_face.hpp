#pragma once
// One side of a smooth connection: a base surface and its trimming polygon T_k (the seed's
// section 2: trimming curves as closed linear polygons in the domain, the trimmed region on
// their left).

#include <string>
#include <utility>
#include <vector>

#include "brep/trimmed_patch.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct BaseFace {
  geom::NurbsSurface surface;
  bool reversed = false;              // the trimmed face's normal is -(Su x Sv)
  // V_0, V_1, ..., V_l = V_0: the vertices in order, closed by repeating the first. On a face
  // closed in u (period_u > 0) the polygon may instead wind once around it: V_l = V_0 plus or
  // minus (period_u, 0), its vertices' u taken continuously (unwrapped) from V_0's.
  std::vector<geom::Vec2> polygon;
  // > 0: the surface closes on itself across its u ends (first and last columns of control
  // points equal), and this is last_u - first_u.
  double period_u = 0.0;
  // The face's other trims in its domain (its other loops, a wall's other end): the deformation
  // leaves them exactly where they are, so that the face still meets its neighbours there.
  std::vector<geom::NurbsCurve2> held = {};
};

// How far the polygon's last vertex lies from its first along u, in periods: 0 for a polygon
// closed in the domain, 1 or -1 for one that winds around a closed face.
int winding(const BaseFace& face, double tol);

// The face's loop `loop` as a polygon through `per_piece` points of every Bezier piece of its
// segments, the other loops held. Throws brep::Error naming `what` and the loop when it does not exist.
BaseFace base_face(const TrimmedPatch& patch, int loop, int per_piece, const std::string& what);

// On a face closed in u whose loop `loop` runs along both sides of the seam (a cylinder wall's
// boundary: one end, the seam, the other end, the seam again), the loop's two ends, each a
// polygon once around the face (period_u set) through `per_piece` points of every Bezier piece,
// the face on its left, the other end and the face's other loops held. Empty for any other face
// or loop.
std::vector<BaseFace> ends_around(const TrimmedPatch& patch, int loop, int per_piece);

// The same two ends as the loop's own Bezier pieces in the loop's order, each running from one
// side of the seam to the other; empty for any other face or loop.
std::vector<std::vector<geom::NurbsCurve2>> end_paths(const TrimmedPatch& patch, int loop);

// Of the candidate loops of two faces, the pair that face each other (the closest centroids
// of their images): a cylinder wall's end nearer the other face.
std::pair<BaseFace, BaseFace> facing(const std::vector<BaseFace>& a, const std::vector<BaseFace>& b);

// Throws brep::Error naming `what` when the polygon has fewer than 3 vertices, is not closed
// (its last vertex more than `tol` from its first, or from its first one period along on a
// closed face), has a vertex outside the domain (in v only, on a closed face) or two
// consecutive ones that coincide, encloses no area (a closed polygon) or crosses itself.
void check_polygon(const BaseFace& face, double tol, const std::string& what);

}  // namespace brep::connect
