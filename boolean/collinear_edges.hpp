#pragma once
// Straight edges of a Boolean result that continue each other through a vertex no third edge
// meets (the top edges of two boxes united along a face, once their top and front faces are
// merged) are one edge: the vertex between them bounds nothing. The union of two boxes sharing
// a face is then a box of twelve edges and eight vertices, not fourteen and ten.

#include "brep/solid.hpp"

namespace brep::boolean {

// The solid with every such pair (or run) of edges joined into one, on both faces they bound,
// relinked within `link_tol`. Straight: each segment's image and the joined segment's image
// within `tol` of the line between the joined ends, the pcurves degree 1 and on one line in
// each face's domain. When the joined solid is not valid (its check finds a defect), the solid
// as it was.
Solid join_collinear_edges(const Solid& solid, double tol, double link_tol);

}  // namespace brep::boolean
