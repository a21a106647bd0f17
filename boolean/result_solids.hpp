#pragma once
// The kept pieces of a Boolean as solids: one per outer shell (its normals pointing away from
// what it encloses), each with the voids (inward-facing shells) that lie inside it. Two
// spheres touching at a point are two solids; a box with a ball taken out is one solid of
// two shells.

#include <vector>

#include "brep/solid.hpp"

namespace brep::boolean {

// Links the patches by geometry within `link_tol` and splits them into solids as above;
// `tol` is the classification tolerance that places a void in its outer shell.
std::vector<Solid> assemble_solids(std::vector<TrimmedPatch> patches, double link_tol, double tol);

// Solids whose interiors are apart (the solids of one Boolean result) as one solid of all
// their shells, linked again within `link_tol`.
Solid merge_shells(const std::vector<Solid>& solids, double link_tol);

}  // namespace brep::boolean
