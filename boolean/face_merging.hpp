#pragma once
// Faces of a Boolean result that lie in one plane, face the same way and meet along an edge
// (the top faces of two boxes side by side, united) are one face: the edge between them bounds
// nothing. Each such set becomes one patch on the plane of its first face, its trims carried
// there exactly (planes are affine in their parameters, so the map between two of them is
// affine and maps NURBS trims to NURBS trims), the edges between them dropped.

#include "brep/solid.hpp"

namespace brep::boolean {

// The solid with every set of coplanar patches that meet along edges merged into one patch
// each, relinked within `link_tol`. Coplanar: the corners of each face's plane within `tol` of
// the other's. A set whose merge cannot be made exactly (a plane not affine in its
// parameters, remaining trims that do not chain into loops one way only, a merged area that
// is not the sum of the faces') stays as it was.
Solid merge_coplanar_faces(const Solid& solid, double tol, double link_tol);

}  // namespace brep::boolean
