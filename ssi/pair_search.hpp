#pragma once
// Pairs of Bezier pieces of A and B, subdivided until each pair is settled: disjoint boxes
// (dropped), separated normal cones (simple: every intersection component in it reaches a
// piece boundary), coincident (A's piece lies on B), or a contact leaf (both pieces so flat
// that their normals agree within the contact cone, and still not separated).

#include <utility>
#include <vector>

#include "ssi/piece_tree.hpp"
#include "ssi/surface_pair.hpp"

namespace brep::ssi {

struct PiecePair {
  int a = -1, b = -1;  // indices in the two piece trees
};

struct PairSearch {
  std::vector<PiecePair> simple, contact, coincident;
  int examined = 0;
};

// Throws brep::Error when more than options.max_pairs pairs would be examined.
PairSearch search_pairs(const SurfacePair& surfaces, PieceTree& a, PieceTree& b);

// Whether the piece of A lies on B: samples on a 3 x 3 grid within `tol` of B's piece.
bool piece_lies_on(const geom::BezierPatch& piece, const geom::BezierPatch& other, double tol);

}  // namespace brep::ssi
