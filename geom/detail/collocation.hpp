#pragma once
// Internal: the spline with given knots that passes through given values at given
// parameters, the one linear solve behind interpolation, fitting and degree elevation.

#include <vector>

#include <Eigen/Core>

namespace brep::geom::detail {

// Control points (one row each) of the degree-p spline on `knots` with s(params[i]) equal to
// row i of `values`. With `wrap` > 0 the spline is periodic: basis function c acts on control
// point c mod wrap, and there are `wrap` unknowns. Throws brep::Error(kSingular) when the
// parameters do not determine the spline (Schoenberg-Whitney fails).
Eigen::MatrixXd solve_collocation(int degree, const std::vector<double>& knots, const std::vector<double>& params,
                                  const Eigen::MatrixXd& values, int wrap = 0);

// Greville abscissae of the knot vector: the averages of p consecutive interior knots.
std::vector<double> greville_abscissae(int degree, const std::vector<double>& knots);

}  // namespace brep::geom::detail
