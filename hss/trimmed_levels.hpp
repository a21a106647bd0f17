#pragma once
// A hierarchical spline surface as trimmed patches: each patch's surface trimmed to the part
// of its rectangle no finer level covers (the seed's D_i), the pieces sharing their sides as
// edges, so the result is one open shell that exports, meshes and renders like any other.

#include <vector>

#include "brep/solid.hpp"
#include "hss/hierarchical_surface.hpp"

namespace brep::hss {

struct TrimmedLevels {
  // Faces linked by shared edges; the sides of the base domain are its only free edges.
  Solid shell;
  // For each face of the shell, the hierarchy's patch it shows (a patch wholly covered by
  // finer levels has no face).
  std::vector<int> patch_of_face;
};

TrimmedLevels trimmed_levels(const HierarchicalSurface& surface);

// The shell as a model (one open shell).
Model to_model(const HierarchicalSurface& surface);

}  // namespace brep::hss
