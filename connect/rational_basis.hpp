#pragma once
// The non-zero rational basis functions R_j(u, v) = w_j N_j(u, v) / W(u, v) of a NURBS surface
// at one point, with their first and second derivatives: S(u, v) = sum_j R_j Q_j is linear in
// the Euclidean control points Q_j once the weights are fixed, which is what the connection's
// energies and constraints need.

#include <vector>

#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct RationalBasis {
  std::vector<int> index;  // control point i * count_v + j
  std::vector<double> value, u, v, uu, uv, vv;
};

RationalBasis rational_basis(const geom::NurbsSurface& s, double u, double v);
// The same into `out`, reusing its storage (the hot loops call this once per quadrature point).
void rational_basis(const geom::NurbsSurface& s, double u, double v, RationalBasis& out);
// Only `index` and `value` (the derivatives' arrays left as they were).
void rational_basis_values(const geom::NurbsSurface& s, double u, double v, RationalBasis& out);

}  // namespace brep::connect
