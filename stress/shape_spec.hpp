#pragma once
// A primitive solid as numbers: what the stress generator draws, what a failing case is
// written down as (a `brep make` command line), and its volume by closed form where it has one.

#include <cstdint>
#include <optional>
#include <string>

#include "brep/primitives.hpp"

namespace brep::stress {

enum class ShapeKind { kBox, kSphere, kCylinder, kCone, kTorus, kBlob };

struct ShapeSpec {
  ShapeKind kind = ShapeKind::kSphere;
  // box: the edge lengths; sphere: (radius); cylinder: (radius, height); cone: (bottom radius,
  // top radius, height); torus: (major, minor); blob: (radius, roughness).
  geom::Vec3 size = geom::Vec3(1, 0, 0);
  Placement at;
  std::uint64_t blob_seed = 1;
};

Solid make_solid(const ShapeSpec& s, const Tolerance& tol = {});
std::optional<double> closed_volume(const ShapeSpec& s);
// The middle of the solid in its local frame (the box's centre, half way up the cylinder).
geom::Vec3 local_centre(const ShapeSpec& s);
// The radius of a ball about the centre that holds the solid.
double bounding_radius(const ShapeSpec& s);
// Scaled about the world origin by `factor` (sizes and positions).
ShapeSpec scaled(const ShapeSpec& s, double factor);
// The arguments of `brep make` that build it, e.g. "sphere --radius 1 --center 0,0,0 ...".
std::string make_arguments(const ShapeSpec& s);
std::string_view to_string(ShapeKind kind);

}  // namespace brep::stress
