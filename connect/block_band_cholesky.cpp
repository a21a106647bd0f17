#include "connect/block_band_cholesky.hpp"

#include <algorithm>
#include <cstring>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::connect {

void BlockBandCholesky::set_sizes(const std::vector<int>& sizes) {
  rows_ = static_cast<int>(sizes.size());
  start_.assign(sizes.size() + 1, 0);
  for (std::size_t i = 0; i < sizes.size(); ++i) start_[i + 1] = start_[i] + sizes[i];
}

void BlockBandCholesky::allocate() {
  offset_.assign(static_cast<std::size_t>(rows_ * (width_ + 1)), 0);
  std::size_t total = 0;
  for (int i = 0; i < rows_; ++i) {
    for (int j = std::max(0, i - width_); j <= i; ++j) {
      offset_[index(i, j)] = total;
      total += static_cast<std::size_t>(size(i)) * static_cast<std::size_t>(size(j));
    }
  }
  storage_.assign(total, 0.0);
}

BlockBandCholesky::BlockBandCholesky(const Eigen::SparseMatrix<double>& a, const std::vector<int>& given,
                                     double repeat_tolerance) {
  // Empty rows dropped (Eigen's products divide by their sizes); rows either side of one are
  // then neighbours, and the band only narrows.
  std::vector<int> sizes;
  for (int size : given) {
    if (size < 0) throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: a block of negative size");
    if (size > 0) sizes.push_back(size);
  }
  set_sizes(sizes);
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
  allocate();
  for (int c = 0; c < a.outerSize(); ++c) {
    const int j = row_of[static_cast<std::size_t>(c)];
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, c); it; ++it) {
      const int i = row_of[static_cast<std::size_t>(it.row())];
      if (i >= j) factor(i, j)(it.row() - start_[static_cast<std::size_t>(i)], c - start_[static_cast<std::size_t>(j)]) = it.value();
    }
  }
  factorize(repeat_tolerance);
}

BlockBandCholesky::BlockBandCholesky(const std::vector<int>& sizes, int width, const BlockFill& fill,
                                     double repeat_tolerance) {
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] <= 0) throw Error(ErrorCode::kInvalidArgument, fmt::format("block band Cholesky: block row {} has size {}", i, sizes[i]));
  }
  if (width < 0) throw Error(ErrorCode::kInvalidArgument, "block band Cholesky: a band of negative width");
  set_sizes(sizes);
  width_ = std::min(width, std::max(0, rows_ - 1));
  allocate();
  for (int i = 0; i < rows_; ++i) {
    for (int j = std::max(0, i - width_); j <= i; ++j) {
      Block block = factor(i, j);
      fill(i, j, block);
    }
  }
  factorize(repeat_tolerance);
}

// Row i of the matrix (still in place: rows are factored in order) is row i - 1's, kept in
// `previous_row` before it was factored, one place along.
bool BlockBandCholesky::repeats(int i, const std::vector<Eigen::MatrixXd>& previous_row) const {
  if (i - 1 - width_ < 0) return false;
  for (int d = 0; d <= width_; ++d) {
    const ConstBlock now = factor(i, i - d);
    const Eigen::MatrixXd& before = previous_row[static_cast<std::size_t>(d)];
    if (now.rows() != before.rows() || now.cols() != before.cols() ||
        std::memcmp(now.data(), before.data(), static_cast<std::size_t>(now.size()) * sizeof(double)) != 0) {
      return false;
    }
  }
  return true;
}

// Left-looking, a block row at a time: each block L(i, j) is A(i, j) less the products of the
// blocks of rows i and j already found, then divided by L(j, j)^T (or factored, on the diagonal).
void BlockBandCholesky::factorize(double repeat_tolerance) {
  std::vector<Eigen::MatrixXd> previous_row(static_cast<std::size_t>(width_ + 1));  // A(i - 1, i - 1 - d)
  // Row i depends on the matrix's row i and the factor's width rows above it: once width rows
  // in a run of repeating ones have each matched the one before, so does every row after.
  int settled = 0;
  inverse_of_.assign(static_cast<std::size_t>(rows_), -1);
  for (int i = 0; i < rows_; ++i) {
    const bool repeating = repeat_tolerance > 0.0 && repeats(i, previous_row);
    if (!repeating) settled = 0;
    if (settled >= std::max(1, width_)) {
      for (int d = 0; d <= width_; ++d) factor(i, i - d) = factor(i - 1, i - 1 - d);
      ++copied_;
      // The run's pivot inverted once: its rows then solve by products, not triangular solves.
      if (inverse_of_[static_cast<std::size_t>(i) - 1] < 0) {
        Eigen::MatrixXd inverse = Eigen::MatrixXd::Identity(size(i), size(i));
        factor(i, i).triangularView<Eigen::Lower>().solveInPlace(inverse);
        inverses_.push_back(std::move(inverse));
        inverse_of_[static_cast<std::size_t>(i) - 1] = static_cast<int>(inverses_.size()) - 1;
      }
      inverse_of_[static_cast<std::size_t>(i)] = inverse_of_[static_cast<std::size_t>(i) - 1];
      continue;
    }
    const int first = std::max(0, i - width_);
    for (int d = 0; repeat_tolerance > 0.0 && d <= width_ && i - d >= 0; ++d) {
      previous_row[static_cast<std::size_t>(d)] = factor(i, i - d);
    }
    for (int j = first; j <= i; ++j) {
      Block target = factor(i, j);
      if (j < i) {
        for (int k = first; k < j; ++k) target.noalias() -= factor(i, k) * factor(j, k).transpose();
        factor(j, j).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(target);
        continue;
      }
      for (int k = first; k < i; ++k) target.selfadjointView<Eigen::Lower>().rankUpdate(factor(i, k), -1.0);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(target);
      if (llt.info() != Eigen::Success) return;
      target.triangularView<Eigen::StrictlyUpper>().setZero();  // rows compared whole
    }
    if (repeating) {
      double largest = 0.0, off = 0.0;
      for (int d = 0; d <= width_; ++d) {
        largest = std::max(largest, factor(i, i - d).cwiseAbs().maxCoeff());
        off = std::max(off, (factor(i, i - d) - factor(i - 1, i - 1 - d)).cwiseAbs().maxCoeff());
      }
      settled = off <= repeat_tolerance * largest ? settled + 1 : 0;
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
  // A few columns (a net's coordinates): coefficient-based products, without the blocked
  // product's set-up, which outweighs the arithmetic at these sizes.
  constexpr Eigen::Index kFewColumns = 4;
  const bool few = b.cols() <= kFewColumns;
  auto subtract = [&](auto&& target, const auto& l, const auto& by) {
    if (few) {
      target.noalias() -= l.lazyProduct(by);
    } else {
      target.noalias() -= l * by;
    }
  };
  Eigen::MatrixXd scratch;
  for (int i = 0; i < rows_; ++i) {
    for (int k = std::max(0, i - width_); k < i; ++k) subtract(rows(i), factor(i, k), rows(k));
    if (const int inverse = inverse_of_[static_cast<std::size_t>(i)]; inverse >= 0) {
      scratch = inverses_[static_cast<std::size_t>(inverse)].lazyProduct(rows(i));
      rows(i) = scratch;
    } else {
      factor(i, i).triangularView<Eigen::Lower>().solveInPlace(rows(i));
    }
  }
  for (int i = rows_ - 1; i >= 0; --i) {
    for (int j = i + 1; j <= std::min(rows_ - 1, i + width_); ++j) subtract(rows(i), factor(j, i).transpose(), rows(j));
    if (const int inverse = inverse_of_[static_cast<std::size_t>(i)]; inverse >= 0) {
      scratch = inverses_[static_cast<std::size_t>(inverse)].transpose().lazyProduct(rows(i));
      rows(i) = scratch;
    } else {
      factor(i, i).transpose().triangularView<Eigen::Upper>().solveInPlace(rows(i));
    }
  }
  return x;
}

}  // namespace brep::connect
