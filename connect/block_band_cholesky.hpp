#pragma once
// Cholesky factorisation of a symmetric positive definite matrix over a control net, in dense
// blocks of one net row each. Energies and conditions on a degree-p net couple a row of control
// points only with the p rows on either side, so the matrix is block-banded and so is its factor;
// dense blocks go at the speed of Eigen's matrix products, several times a simplicial sparse
// factorisation's on the same band (which also fills it).

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace brep::connect {

class BlockBandCholesky {
 public:
  // `a`: n x n with n a multiple of `block`, unknown r in block row r / block; only its lower
  // block band is read, the band's width taken from the entries themselves.
  BlockBandCholesky(const Eigen::SparseMatrix<double>& a, int block);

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

  int block_ = 0, rows_ = 0, width_ = 0;
  bool ok_ = false;
  std::vector<Eigen::MatrixXd> blocks_;  // L(i, j) for i - width <= j <= i, row by row
};

}  // namespace brep::connect
