#include "connect/block_band_cholesky.hpp"

#include <algorithm>

#include <Eigen/Cholesky>

#include "base/error.hpp"

namespace brep::connect {

BlockBandCholesky::BlockBandCholesky(const Eigen::SparseMatrix<double>& a, const std::vector<int>& given) {
  // Empty rows dropped (Eigen's products divide by their sizes); rows either side of one are
  // then neighbours, and the band only narrows.
  std::vector<int> sizes;
  for (int size : given) {
    if (size < 0) throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: a block of negative size");
    if (size > 0) sizes.push_back(size);
  }
  rows_ = static_cast<int>(sizes.size());
  start_.assign(sizes.size() + 1, 0);
  for (std::size_t i = 0; i < sizes.size(); ++i) start_[i + 1] = start_[i] + sizes[i];
  if (a.rows() != a.cols() || a.rows() != start_.back()) {
    throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: the matrix is not square in whole blocks");
  }
  // Each unknown's block row.
  std::vector<int> row_of(static_cast<std::size_t>(a.rows()));
  for (int i = 0; i < rows_; ++i) std::fill(row_of.begin() + start_[i], row_of.begin() + start_[i + 1], i);
  for (int c = 0; c < a.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      width_ = std::max(width_, row_of[static_cast<std::size_t>(it.row())] - row_of[static_cast<std::size_t>(c)]);
    }
  }
  blocks_.resize(static_cast<std::size_t>(rows_ * (width_ + 1)));
  for (int i = 0; i < rows_; ++i) {
    for (int j = std::max(0, i - width_); j <= i; ++j) factor(i, j).setZero(sizes[static_cast<std::size_t>(i)], sizes[static_cast<std::size_t>(j)]);
  }
  for (int c = 0; c < a.outerSize(); ++c) {
    const int j = row_of[static_cast<std::size_t>(c)];
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int i = row_of[static_cast<std::size_t>(it.row())];
      if (i >= j) factor(i, j)(it.row() - start_[static_cast<std::size_t>(i)], c - start_[static_cast<std::size_t>(j)]) = it.value();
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
  if (b.rows() != start_.back()) throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: the right-hand side has the wrong size");
  Eigen::MatrixXd x = b;
  auto rows = [&](int i) {
    return x.middleRows(start_[static_cast<std::size_t>(i)], start_[static_cast<std::size_t>(i) + 1] - start_[static_cast<std::size_t>(i)]);
  };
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
