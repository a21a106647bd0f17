#pragma once
// Gauss-Legendre nodes and weights on [0, 1], the quadrature rule every integral of the
// engine uses (arc length here; areas and volumes in brep/).

#include <span>

namespace brep::geom {

struct QuadratureRule {
  std::span<const double> nodes;    // in [0, 1]
  std::span<const double> weights;  // summing to 1
};

// The n-point rule, exact for polynomials of degree 2n - 1; n in [1, 16].
QuadratureRule gauss_legendre(int n);

}  // namespace brep::geom
