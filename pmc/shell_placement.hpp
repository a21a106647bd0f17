#pragma once
// Where a solid's voids lie, which brep::check cannot judge (brep/ classifies no points): every
// void (a shell enclosing negative volume) must lie inside the solid's outer shell and outside
// every other void. A void outside the outer shell, one crossing it, or a void inside another
// void are reported as misnested shells (DefectKind::kMisnestedShells), each naming the void
// by its first patch and the point that shows it.

#include <vector>

#include "base/tolerance.hpp"
#include "brep/solid.hpp"
#include "brep/validity.hpp"

namespace brep::pmc {

struct ShellPlacementOptions {
  Tolerance tolerance;
  int probes_per_void = 9;  // points of a void classified, taken from its patches in turn
};

// Up to `count` points inside the trimmed patches of `shell`, off their trims (where shells
// may touch), taken from its patches in turn: what to classify a shell by against others.
std::vector<geom::Vec3> shell_probes(const Solid& shell, double linear, int count);

// Empty unless the solid has one outer shell and voids (brep::check reports the rest) placed
// wrongly.
std::vector<Defect> void_placement_defects(const Solid& solid, const ShellPlacementOptions& options = {});

// A closed solid's whole validity: brep::check's defects and, where it finds none (the
// classifier needs sound shells), where its voids lie.
std::vector<Defect> solid_defects(const Solid& solid, const Tolerance& tol = {});

}  // namespace brep::pmc
