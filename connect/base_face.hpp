#pragma once
// One side of a smooth connection: a base surface and its trimming polygon T_k (the seed's
// section 2: trimming curves as closed linear polygons in the domain, the trimmed region on
// their left).

#include <string>
#include <vector>

#include "brep/trimmed_patch.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct BaseFace {
  geom::NurbsSurface surface;
  bool reversed = false;              // the trimmed face's normal is -(Su x Sv)
  // V_0, V_1, ..., V_l = V_0: the vertices in order, closed by repeating the first.
  std::vector<geom::Vec2> polygon;
};

// The face's loop `loop` as a polygon through `per_piece` points of every Bezier piece of its
// segments. Throws brep::Error naming `what` and the loop when it does not exist.
BaseFace base_face(const TrimmedPatch& patch, int loop, int per_piece, const std::string& what);

// Throws brep::Error naming `what` when the polygon has fewer than 3 vertices, is not closed
// (its last vertex more than `tol` from its first), has a vertex outside the domain or two
// consecutive ones that coincide, encloses no area or crosses itself.
void check_polygon(const BaseFace& face, double tol, const std::string& what);

}  // namespace brep::connect
