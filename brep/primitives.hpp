#pragma once
// Exact primitives as valid, linked solids of rational NURBS patches with outward normals,
// in any placement. Parameters are checked: a non-positive size is a brep::Error naming it.

#include <cstdint>
#include <vector>

#include "base/tolerance.hpp"
#include "brep/solid.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep {

// A right-handed frame: origin, axis (local z) and reference direction (local x, made
// orthogonal to the axis). Both directions are normalised; parallel ones are an error.
struct Placement {
  geom::Vec3 origin = geom::Vec3::Zero();
  geom::Vec3 axis = geom::Vec3::UnitZ();
  geom::Vec3 ref_direction = geom::Vec3::UnitX();
};

// Box with one corner at the origin, edges along local x, y, z of the given lengths.
Solid make_box(const geom::Vec3& size, const Placement& at = {}, const Tolerance& tol = {});
Solid make_sphere(double radius, const Placement& at = {}, const Tolerance& tol = {});
// Base disk at the origin, extending along the axis.
Solid make_cylinder(double radius, double height, const Placement& at = {}, const Tolerance& tol = {});
// Truncated cone: bottom radius r0 at the origin, top radius r1 at height; one radius may be
// zero (an apex).
Solid make_cone(double r0, double r1, double height, const Placement& at = {}, const Tolerance& tol = {});
// Torus about the axis: major radius (to the tube's centre) and minor radius (of the tube).
Solid make_torus(double major, double minor, const Placement& at = {}, const Tolerance& tol = {});
// Extrusion by `height` along the local z axis of a closed profile in the local xy plane (a
// chain of 2D curves, each starting where the previous ends, either orientation).
Solid make_prism(const std::vector<geom::NurbsCurve2>& profile, double height, const Placement& at = {},
                 const Tolerance& tol = {});
// Revolution about the local z axis of a profile in the local xz half-plane (x >= 0): either
// open, from a point on the axis to another one, or closed and clear of the axis.
Solid make_revolution(const geom::NurbsCurve3& profile, const Placement& at = {}, const Tolerance& tol = {});
// A free-form closed solid: a sphere of the given radius perturbed by up to `roughness` (a
// fraction of the radius) from `seed`, as one polynomial bicubic patch with non-uniform knots,
// periodic around the axis and pinched at the poles.
Solid make_blob(double radius, double roughness, std::uint64_t seed, const Placement& at = {},
                const Tolerance& tol = {});

}  // namespace brep
