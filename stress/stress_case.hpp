#pragma once
// One stress case: a solid and the tools it is combined with, drawn from a family of inputs
// that targets a failure mode, with the volumes a closed form gives where one exists. The
// same (seed, index) always gives the same case: that is how a failure is reproduced.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "boolean/boolean.hpp"
#include "stress/shape_spec.hpp"

namespace brep::stress {

enum class Family {
  kGeneral,         // two primitives in general position
  kPointContact,    // touching at a point (spheres, a sphere on a face or a corner, a cone's apex)
  kCurveTangent,    // touching along a line or a circle (inscribed, resting, a torus on a cap edge)
  kCoincident,      // identical solids, whole and partly shared faces, one surface parametrised twice
  kSharedEdge,      // solids meeting along an edge or at a vertex, edges on edges
  kNearCoincident,  // faces 0.1x, 1x and 10x the tolerance apart, overlapping or not
  kTinyOverlap,     // overlaps of 1e-6 to 1e-3 of the size
  kNested,          // one inside the other, or disjoint
  kPoleSeam,        // poles and seams of spheres, cylinders and tori inside the other solid or on its faces
  kExtreme,         // sizes from 1e-3 to 1e3, thin plates and needles
  kRepeated,        // ten Booleans deep, each result the next operand
};
inline constexpr int kFamilyCount = 11;

std::string_view to_string(Family f);
std::optional<Family> family_from_string(std::string_view name);
std::vector<Family> all_families();

// One Boolean of the running solid with a tool. All three operations are run and checked;
// `carry` is the one whose result the next step starts from.
struct Step {
  ShapeSpec tool;
  boolean::Operation carry = boolean::Operation::kUnion;
  std::optional<double> running_volume;  // of the solid before this step, by closed form
  std::optional<double> intersection;    // of the running solid and the tool, by closed form
};

struct StressCase {
  Family family = Family::kGeneral;
  std::uint64_t seed = 0;
  int index = 0;
  std::string what;  // the variant, for people ("spheres touching at a point")
  ShapeSpec first;
  std::vector<Step> steps;  // one for a pair
  double tolerance = 1e-7;
};

// Case `index` of the run with `seed`: families are taken in turn from `families` (all of them
// when empty), the variant and the numbers drawn from (seed, index).
StressCase generate_case(std::uint64_t seed, int index, std::span<const Family> families = {});

}  // namespace brep::stress
