#pragma once
// The planar arrangement of a patch's domain: its trim loops and the cut curves that cross its
// trimmed region split it into faces. Each face is returned as its boundary cycles, oriented
// with the face on their left (outer boundaries counter-clockwise, holes clockwise), ready for
// CsgTree2D::from_handedness once the faces to keep are chosen.

#include <vector>

#include "brep/trim_loop.hpp"
#include "brep/trimmed_patch.hpp"

namespace brep::boolean {

struct Cycle {
  TrimLoop loop;
  std::vector<bool> is_cut;  // per segment: part of a cut curve (else of an old trim)
  // Per segment: the index of its cut curve and which piece of it (a cut is split where
  // another one ends on it); -1 for trims.
  std::vector<int> cut, piece;
};

// `cuts`: curves in the patch's domain that run inside its trimmed region from boundary to
// boundary (or to each other's ends, or to a point inside another one), or are closed; `splits`: more points on the trims where
// they must be cut (ends of edges that run along them). `ptol`: the parametric tolerance at
// which ends meet; `reach`: the distance in 3D at which nearby ends meet too. Throws
// brep::Error when the arrangement does not close up (a dangling end).
std::vector<Cycle> arrange(const TrimmedPatch& patch, const std::vector<geom::NurbsCurve2>& cuts,
                           const std::vector<geom::Vec2>& splits, double ptol, double reach);

}  // namespace brep::boolean
