#pragma once
// Where more than two faces meet along one edge (two boxes touching along an edge: four),
// which of them are twins. Each face leaves the edge as a half-plane; sorted by angle around
// the edge, the sectors between them alternate between inside and outside the solid, and the
// two faces that bound one inside sector are paired. That keeps each lump of material a
// manifold shell of its own instead of a surface that passes through itself.

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "brep/solid.hpp"

namespace brep {

// Pairs of indices into `uses`, or nullopt when the order is ambiguous: a face whose
// direction off the edge cannot be found, two faces closer than `angle_tolerance` (radians)
// around it (tangent there), or sectors that do not alternate. `axis` is the edge's
// direction; each use is evaluated at its segment's middle.
std::optional<std::vector<std::pair<int, int>>> pair_around_edge(const std::vector<TrimmedPatch>& patches,
                                                                std::span<const SegmentUse> uses,
                                                                const geom::Vec3& axis, double angle_tolerance);

}  // namespace brep
