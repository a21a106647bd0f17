#pragma once
// A trimmed region as its connected faces.

#include <vector>

#include "brep/csg_tree.hpp"

namespace brep {

// One tree per island of `region`, holding that island and the lakes directly inside it (an
// island inside a lake is a face of its own). A region of one island is returned as it is.
std::vector<CsgTree2D> region_faces(const CsgTree2D& region, double tol);

}  // namespace brep
