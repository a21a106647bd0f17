#pragma once
// Boolean set operations on closed trimmed-NURBS solids by the boundary formula
//   b(A u B) = (bA n cB) u (bB n cA),  b(A n B) = (bA n iB) u (bB n iA),
//   b(A - B) = (bA n cB) u (bB n iA)
// (the seed's section 5): the untrimmed surfaces of every overlapping patch pair are
// intersected (ssi/), the branches cut down to both trimmed regions, each patch's domain split
// along them, every piece classified by one interior point against the other solid (pmc/),
// the pieces the formula keeps collected as the result's patches, and their boundaries linked.

#include <cstddef>
#include <string>

#include "brep/solid.hpp"

namespace brep::boolean {

enum class Operation { kUnion, kIntersection, kDifference };

// "union", "intersection", "difference"; and back (nullopt for anything else).
std::string_view to_string(Operation op);

struct BooleanOptions {
  double tolerance = 1e-7;  // linear: linking edges, classification's "on" band
  // Faces just a tolerance apart are on the fence: their pieces may come out a tolerance off
  // their twins, an invalid result. Then the operation runs again at twice the tolerance, up
  // to this many times the given one (1: never); the result's Model::tolerance says which held.
  double max_tolerance_growth = 4.0;
  // Intersection curves are fitted within this fraction of each patch pair's size (and within
  // a tenth of the tolerance). At 1e-9 some volumes were up to 3e-9 off their closed forms (the
  // tricylinder, a ball through every side of a box); at 1e-10 they are within 3e-10.
  double fit_tolerance = 1e-10;
  int threads = 0;          // surface pairs in parallel; 0: all cores
  // Seconds the operation may take before it gives up with a brep::Error; 0: no limit.
  double time_limit = 0.0;
  // Bytes the heap may grow by during the operation before it gives up likewise; 0: no limit.
  // (The growth of the whole process: see base/budget.hpp.)
  std::size_t memory_limit = 0;
  // Faces of the result in one plane, facing the same way and meeting along an edge (the
  // tops of two boxes side by side, united) become one face (boolean/face_merging.hpp), and
  // straight edges continuing each other through a vertex nothing else meets become one edge
  // (boolean/collinear_edges.hpp).
  bool merge_coplanar_faces = true;
};

struct BooleanStats {
  int patch_pairs = 0;  // pairs of patches whose boxes overlap
  int branches = 0;     // SSI branches over all pairs
  int cuts = 0;         // pieces of branches inside both trimmed regions
  double tolerance = 0.0;  // the tolerance the result was made at (see max_tolerance_growth)
};

// A op B for closed solids. The result may be empty (no solid) or hold several shells in one
// solid. Throws brep::Error naming the open edges of an operand that is not closed, and the
// patches where a step fails (an SSI bound, a region that cannot be classified, the time limit).
Model combine(Operation op, const Solid& a, const Solid& b, const BooleanOptions& options = {},
              BooleanStats* stats = nullptr);

// The union of a model's solids, as one solid (several shells where they do not meet). Throws
// brep::Error when the model has none.
Solid unite(const Model& m, const BooleanOptions& options = {});

// The solids of one Boolean result (their interiors apart) as one solid of all their shells,
// without another Boolean. Throws brep::Error when the result is empty.
Solid as_one_solid(const Model& result, const BooleanOptions& options = {});

// Models: each stands for the union of its solids (an assembly's parts merged first), then the
// operation. Throws brep::Error when a model has no solid.
Model combine(Operation op, const Model& a, const Model& b, const BooleanOptions& options = {},
              BooleanStats* stats = nullptr);

}  // namespace brep::boolean
