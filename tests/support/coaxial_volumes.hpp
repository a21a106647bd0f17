#pragma once
// Reference volumes of Booleans of solids of revolution about one axis, by integrating the
// exact area of each cross-section along the axis: what coaxial placements are checked
// against where no textbook formula covers the pair (a cone through a sphere, a torus on a
// cylinder's cap edge).

#include <functional>
#include <optional>
#include <vector>

namespace brep::test {

// The radii a solid of revolution covers at one height: all of [inner, outer] (inner = 0 for
// a disk, > 0 for a torus's annulus).
struct RadialSpan {
  double inner = 0.0, outer = 0.0;
};
// A solid's cut at height z along the common axis; none where it has no material.
using CrossSection = std::function<std::optional<RadialSpan>(double z)>;

enum class CoaxialOperation { kUnion, kIntersection, kDifference };

// The volume of `a op b` between heights z0 and z1 (which hold both solids), integrated
// adaptively to `tolerance` (absolute), in pieces between the heights where a section starts or
// ends or one section's radius passes the other's (found on a grid of 4000, so that features
// thinner than 1/4000 of [z0, z1] need `breaks` of their own).
double coaxial_volume(CoaxialOperation op, const CrossSection& a, const CrossSection& b, double z0, double z1,
                      std::vector<double> breaks = {}, double tolerance = 1e-13);

// The cross-sections of the primitives, in their own frames (axis along z, base at z = 0).
CrossSection sphere_section(double radius, double centre_z = 0.0);
CrossSection cylinder_section(double radius, double z0, double z1);
CrossSection cone_section(double r0, double r1, double z0, double z1);
CrossSection torus_section(double major, double minor, double centre_z = 0.0);

}  // namespace brep::test
