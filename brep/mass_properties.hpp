#pragma once
// Volume, surface area and centroid of solids, and the area of trimmed patches, by the
// divergence theorem over the trimmed patches. Each patch integral over its trimmed region R
// becomes a loop integral by Green's theorem, int_R f du dv = sum over loops of the integral
// of F dv with F(u, v) = int_{u0}^{u} f(s, v) ds, so the quadrature follows the trim curves
// exactly; the inner integral runs span by span of the surface (Gauss-Legendre, exact for
// polynomial surfaces, adaptive for rational ones).

#include <span>

#include "brep/solid.hpp"
#include "geom/adaptive_quadrature.hpp"

namespace brep {

struct MassProperties {
  double volume = 0.0;  // negative for an inside-out solid
  double area = 0.0;
  geom::Vec3 centroid = geom::Vec3::Zero();  // of the volume
};

MassProperties mass_properties(const Solid& solid, const geom::QuadratureOptions& options = {});
// The same over some of a solid's patches (a closed shell of it).
MassProperties mass_properties(std::span<const TrimmedPatch> patches, const geom::QuadratureOptions& options = {});

// Area of the trimmed patch in model space.
double patch_area(const TrimmedPatch& patch, const geom::QuadratureOptions& options = {});

}  // namespace brep
