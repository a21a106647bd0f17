#pragma once
// Segments of a Boolean's result that found no twin because the two faces along one curve put
// their vertices in different places (a circle that starts at each face's own seam, a cut
// one face splits where the other does not): each is split at the ends of the other
// unmatched segments that lie on its image, so that both sides get the same vertices.

#include <vector>

#include "brep/solid.hpp"

namespace brep::boolean {

// `linked`: `patches` as link_by_geometry linked them within `reach`. Splits the patches'
// unmatched segments in place; true when it split any (link them again).
bool split_unmatched_segments(const Solid& linked, std::vector<TrimmedPatch>& patches, double reach);

}  // namespace brep::boolean
