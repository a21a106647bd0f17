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
  std::vector<PiecePair> simple, contact;
  // Pieces of A that lie on B, and pieces of B that lie on A (each once).
  std::vector<int> coincident_a, coincident_b;
  int examined = 0;
};

// Throws brep::Error when more than options.max_pairs pairs would be examined. `coplanar`:
// the surfaces are planes in one plane (ssi/coplanar_planes.hpp), which share regions and no
// curve: pieces are split only to find the regions, and no pair is simple or a contact leaf.
PairSearch search_pairs(const SurfacePair& surfaces, PieceTree& a, PieceTree& b, bool coplanar = false);

// Which of the piece's samples on a 3 x 3 grid lie within `tol` of the surface: bit 3 i + j
// for sample (i, j). All nine: the piece lies on it. None where the centre does not (no
// block of samples can then be on it).
int samples_on(const geom::BezierPatch& piece, const geom::NurbsSurface& surface, double tol);
// Whether the samples on the surface cover a 2 x 2 block of the grid: a region in common, not
// a tangent curve (which only ever meets a line of samples).
bool covers_block(int samples);

}  // namespace brep::ssi
