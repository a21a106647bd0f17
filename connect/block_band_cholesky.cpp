#include "connect/block_band_cholesky.hpp"

#include <algorithm>

#include <Eigen/Cholesky>

#include "base/error.hpp"

namespace brep::connect {

BlockBandCholesky::BlockBandCholesky(const Eigen::SparseMatrix<double>& a, int block) : block_(block) {
  if (block <= 0 || a.rows() != a.cols() || a.rows() % block != 0) {
    throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: the matrix is not square in whole blocks");
  }
  rows_ = static_cast<int>(a.rows()) / block;
  for (int c = 0; c < a.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      width_ = std::max(width_, static_cast<int>(it.row()) / block - c / block);
    }
  }
  blocks_.assign(static_cast<std::size_t>(rows_ * (width_ + 1)), Eigen::MatrixXd::Zero(block, block));
  for (int c = 0; c < a.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int i = static_cast<int>(it.row()) / block, j = c / block;
      if (i >= j) factor(i, j)(it.row() % block, c % block) = it.value();
    }
  }
  factorize();
}

// Left-looking, a block row at a time: each block L(i, j) is A(i, j) less the products of the
// blocks of rows i and j already found, then divided by L(j, j)^T (or factored, on the diagonal).
void BlockBandCholesky::factorize() {
  for (int i = 0; i < rows_; ++i) {
    const int first = std::max(0, i - width_);
    for (int j = first; j <= i; ++j) {
      Eigen::MatrixXd& target = factor(i, j);
      if (j < i) {
        for (int k = first; k < j; ++k) target.noalias() -= factor(i, k) * factor(j, k).transpose();
        factor(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(target);
        continue;
      }
      for (int k = first; k < i; ++k) target.selfadjointView<Eigen::Lower>().rankUpdate(factor(i, k), -1.0);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(target);
      if (llt.info() != Eigen::Success) return;
    }
  }
  ok_ = true;
}

Eigen::MatrixXd BlockBandCholesky::solve(const Eigen::MatrixXd& b) const {
  if (!ok_) throw Error(ErrorCode::kSingular, "block band Cholesky: the matrix is not positive definite");
  Eigen::MatrixXd x = b;
  auto rows = [&](int i) { return x.middleRows(static_cast<Eigen::Index>(i) * block_, block_); };
  for (int i = 0; i < rows_; ++i) {
    for (int k = std::max(0, i - width_); k < i; ++k) rows(i).noalias() -= factor(i, k) * rows(k);
    factor(i, i).triangularView<Eigen::Lower>().solveInPlace(rows(i));
  }
  for (int i = rows_ - 1; i >= 0; --i) {
    for (int j = i + 1; j <= std::min(rows_ - 1, i + width_); ++j) rows(i).noalias() -= factor(j, i).transpose() * rows(j);
    factor(i, i).triangularView<Eigen::Lower>().transpose().solveInPlace(rows(i));
  }
  return x;
}

}  // namespace brep::connect
