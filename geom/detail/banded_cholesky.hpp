#pragma once
// Internal: symmetric positive definite systems whose matrix is banded (the normal equations
// of B-spline fits: a control point meets only its degree neighbours), solved by Cholesky in
// the band, O(n w^2) time for half-bandwidth w and no allocation beyond the band.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace brep::geom::detail {

class BandedSystem {
 public:
  BandedSystem(int n, int half_bandwidth, int columns)
      : n_(n), w_(half_bandwidth), band_(static_cast<std::size_t>(n * (half_bandwidth + 1)), 0.0),
        rhs_(Eigen::MatrixXd::Zero(n, columns)) {}

  // A(i, j) += value for |i - j| <= w, i >= j (the upper half is implied).
  void add(int i, int j, double value) { at(i, i - j) += value; }
  Eigen::MatrixXd& rhs() { return rhs_; }

  // Solves in place; false when the matrix is not positive definite (to rounding).
  bool solve(Eigen::MatrixXd& x) {
    for (int i = 0; i < n_; ++i) {
      for (int j = std::max(0, i - w_); j <= i; ++j) {
        double sum = at(i, i - j);
        for (int k = std::max(0, i - w_); k < j; ++k) sum -= at(i, i - k) * at(j, j - k);
        if (i == j) {
          if (!(sum > 0.0)) return false;
          at(i, 0) = std::sqrt(sum);
        } else {
          at(i, i - j) = sum / at(j, 0);
        }
      }
    }
    x = rhs_;
    for (int i = 0; i < n_; ++i) {
      for (int k = std::max(0, i - w_); k < i; ++k) x.row(i) -= at(i, i - k) * x.row(k);
      x.row(i) /= at(i, 0);
    }
    for (int i = n_ - 1; i >= 0; --i) {
      for (int k = i + 1; k <= std::min(n_ - 1, i + w_); ++k) x.row(i) -= at(k, k - i) * x.row(k);
      x.row(i) /= at(i, 0);
    }
    return true;
  }

 private:
  double& at(int i, int d) { return band_[static_cast<std::size_t>(i * (w_ + 1) + d)]; }
  int n_, w_;
  std::vector<double> band_;
  Eigen::MatrixXd rhs_;
};

}  // namespace brep::geom::detail
