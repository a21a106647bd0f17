#pragma once
// Start points: where an iso-parametric curve of one piece (one of its four edges, or an
// iso-line through a contact point) crosses the other piece. Found by subdividing the curve
// and the piece together while their boxes overlap, then Newton on the whole surfaces with the
// curve's fixed parameter as the fourth equation.

#include <vector>

#include "geom/bezier_patch.hpp"
#include "ssi/surface_pair.hpp"

namespace brep::ssi {

// The iso-line of `on` (a piece of A when on_a, else of B) at parameter `value` along d
// (kU: u = value, the curve runs along v), intersected with `other` (a piece of the other
// surface). Appends the states found.
void iso_line_crossings(const SurfacePair& surfaces, const geom::BezierPatch& on, bool on_a, geom::Direction d,
                        double value, const geom::BezierPatch& other, std::vector<State>& out);

// The four edges of each piece against the other.
void pair_edge_crossings(const SurfacePair& surfaces, const geom::BezierPatch& pa, const geom::BezierPatch& pb,
                         std::vector<State>& out);

}  // namespace brep::ssi
