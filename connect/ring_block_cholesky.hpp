#pragma once
// Cholesky factorisation of a symmetric positive definite block tridiagonal matrix closed into a
// ring (block row m coupled with m - 1 and m + 1, mod n), blocks of a size fixed at compile
// time: a least-squares fit of a closed piecewise curve, each joint's unknowns coupled only with
// its neighbours'. Taken in the order 0 .. n - 1, the ring's closing coupling fills in only the
// last block row (an arrow), so the factor has three blocks a row and each step is a few
// fixed-size products that the compiler unrolls: about a quarter of the arithmetic of the same
// ring folded into a band of pairs (folded_ring.hpp), which doubles the blocks.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::connect {

template <int B>
class RingBlockCholesky {
 public:
  using Block = Eigen::Matrix<double, B, B>;
  using Column = Eigen::Matrix<double, B, 1>;

  // diagonal[m] = A(m, m); coupling[m] = A(m + 1 mod n, m); n >= 3.
  RingBlockCholesky(const std::vector<Block>& diagonal, const std::vector<Block>& coupling) : n_(static_cast<int>(diagonal.size())) {
    if (n_ < 3 || coupling.size() != diagonal.size()) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("ring block Cholesky: {} diagonal blocks and {} couplings (at least 3 of each, "
                                                           "as many of each)", diagonal.size(), coupling.size()));
    }
    const std::size_t n = diagonal.size();
    pivot_.resize(n);
    below_.resize(n);
    last_.resize(n);
    Block closing = diagonal[n - 1];  // A(n-1, n-1) less the last row's products
    for (std::size_t m = 0; m + 1 < n; ++m) {
      Block d = diagonal[m];
      if (m > 0) d.noalias() -= below_[m - 1] * below_[m - 1].transpose();
      Eigen::LLT<Block> llt(d);
      if (llt.info() != Eigen::Success) return;
      pivot_[m] = llt.matrixL();
      // The last row: A(n-1, m) is the closing coupling at m = 0 and the ordinary one at n - 2.
      Block last = Block::Zero();
      if (m == 0) last += coupling[n - 1].transpose();
      if (m + 2 == n) last += coupling[m];
      if (m > 0) last.noalias() -= last_[m - 1] * below_[m - 1].transpose();
      last_[m] = right_divide(last, m);
      closing.noalias() -= last_[m] * last_[m].transpose();
      if (m + 2 < n) below_[m] = right_divide(coupling[m], m);
    }
    Eigen::LLT<Block> llt(closing);
    if (llt.info() != Eigen::Success) return;
    pivot_[n - 1] = llt.matrixL();
    ok_ = true;
  }

  // False when the matrix is not positive definite (to rounding): nothing can be solved. A
  // matrix with NaNs in it can pass (Eigen's LLT does not look for them); its solution is then
  // not finite, which the caller checks.
  bool ok() const { return ok_; }

  // A^-1 b, b with B n rows.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
    if (!ok_) throw Error(ErrorCode::kSingular, "ring block Cholesky: the matrix is not positive definite");
    if (b.size() != static_cast<Eigen::Index>(B) * n_) {
      throw Error(ErrorCode::kInvalidArgument, "ring block Cholesky: the right-hand side has the wrong size");
    }
    const std::size_t n = static_cast<std::size_t>(n_);
    std::vector<Column> y(n);
    Column tail = b.template segment<B>(B * (n_ - 1));
    for (std::size_t m = 0; m + 1 < n; ++m) {
      Column r = b.template segment<B>(B * static_cast<Eigen::Index>(m));
      if (m > 0) r.noalias() -= below_[m - 1] * y[m - 1];
      y[m] = pivot_[m].template triangularView<Eigen::Lower>().solve(r);
      tail.noalias() -= last_[m] * y[m];
    }
    y[n - 1] = pivot_[n - 1].template triangularView<Eigen::Lower>().solve(tail);
    Eigen::VectorXd x(b.size());
    const Column end = pivot_[n - 1].transpose().template triangularView<Eigen::Upper>().solve(y[n - 1]);
    x.template segment<B>(B * (n_ - 1)) = end;
    Column next = end;
    for (std::size_t m = n - 1; m-- > 0;) {
      Column r = y[m];
      r.noalias() -= last_[m].transpose() * end;
      if (m + 2 < n) r.noalias() -= below_[m].transpose() * next;
      next = pivot_[m].transpose().template triangularView<Eigen::Upper>().solve(r);
      x.template segment<B>(B * static_cast<Eigen::Index>(m)) = next;
    }
    return x;
  }

 private:
  // a L(m, m)^-T.
  Block right_divide(const Block& a, std::size_t m) const {
    return pivot_[m].template triangularView<Eigen::Lower>().solve(a.transpose()).transpose();
  }

  int n_ = 0;
  bool ok_ = false;
  std::vector<Block> pivot_;  // L(m, m)
  std::vector<Block> below_;  // L(m + 1, m), m < n - 2
  std::vector<Block> last_;   // L(n - 1, m), m < n - 1
};

}  // namespace brep::connect
