#pragma once
// Cholesky factorisation of a symmetric positive definite matrix over a control net, in dense
// blocks of one net row each. Energies and conditions on a degree-p net couple a row of control
// points only with the p rows on either side, so the matrix is block-banded and so is its factor;
// dense blocks go at the speed of Eigen's matrix products, several times a simplicial sparse
// factorisation's on the same band (which also fills it). Rows may differ in size: a deformation
// confined to the control points near a curve keeps only those of each net row.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace brep::connect {

class BlockBandCholesky {
 public:
  // `a`: n x n, unknowns numbered block row by block row, `sizes` the rows' sizes (summing to
  // n; a row may be empty); only the lower block band is read, its width taken from the entries.
  BlockBandCholesky(const Eigen::SparseMatrix<double>& a, const std::vector<int>& sizes);

  // False when a pivot block is not positive definite (to rounding): nothing can be solved.
  bool ok() const { return ok_; }
  int bandwidth() const { return width_; }  // in blocks

  // A^-1 b, b with n rows and any number of columns.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  Eigen::MatrixXd& factor(int i, int j) { return blocks_[static_cast<std::size_t>(i * (width_ + 1) + (i - j))]; }
  const Eigen::MatrixXd& factor(int i, int j) const {
    return blocks_[static_cast<std::size_t>(i * (width_ + 1) + (i - j))];
  }
  void factorize();

  int rows_ = 0, width_ = 0;
  std::vector<int> start_;  // first unknown of each block row, and n at the end
  bool ok_ = false;
  std::vector<Eigen::MatrixXd> blocks_;  // L(i, j) for i - width <= j <= i, row by row
};

}  // namespace brep::connect
