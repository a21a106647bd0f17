#pragma once
// The thin-plate energy of a displacement of a surface's control points (the smooth-connection
// seed, eq. 20-24): E(V) = 1/2 int int alpha F1 + beta F2 + gamma F3 du dv over the domain, with
// F1 = Vuu^2 + Vvv^2 + Vuv^2 + Vuu Vvv (bending), F2 = Vu^2 + Vv^2 + Vu Vv (stretching) and
// F3 = V^2 (spring), for V(u, v) = sum_j R_j(u, v) dQ_j, R_j the surface's rational basis
// functions (weights held fixed). It is the quadratic form E = 1/2 dQ^T A dQ, per coordinate.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct EnergyWeights {
  double bending = 1.0;     // alpha
  double stretching = 0.1;  // beta
  double spring = 0.01;     // gamma; positive keeps the matrix definite

  // The surface's own shape: the spring left out (it depends on where the origin is).
  EnergyWeights of_shape() const { return {.bending = bending, .stretching = stretching, .spring = 0.0}; }
};

// A, count_u * count_v square, control point (i, j) at i * count_v + j. Gauss-Legendre on every
// knot span (exact for polynomial surfaces). Throws brep::Error for negative weights or all
// three zero. With `columns` (one flag per control point) a polynomial surface's matrix has only
// those columns filled, the others empty: for a solve that reads no more (a rational one is
// filled whole).
Eigen::SparseMatrix<double> thin_plate_matrix(const geom::NurbsSurface& s, const EnergyWeights& weights,
                                              const std::vector<char>* columns = nullptr);

// 1/2 sum over the columns d of displacement (one per coordinate, or per coordinate of every
// blend side by side) of d^T A d, for A sparse or dense.
template <class Matrix>
double thin_plate_energy(const Matrix& a, const Eigen::MatrixXd& displacement) {
  const Eigen::MatrixXd pulled = a * displacement;
  return 0.5 * displacement.cwiseProduct(pulled).sum();
}

}  // namespace brep::connect
