#include "connect/constrained_minimum.hpp"

#include <algorithm>
#include <vector>

#include <Eigen/OrderingMethods>
#include <Eigen/QR>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::connect {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

[[noreturn]] void singular(const std::string& message) { throw Error(ErrorCode::kSingular, message); }

// The constraints (rows of B) that are independent, in increasing order: a column-pivoting QR
// of B^T restricted to the unknowns the constraints touch (dense; Eigen's sparse QR does not
// reveal rank reliably). Pivots below `threshold` x the largest count as dependent.
std::vector<int> independent_rows(const Sparse& b_matrix, double threshold) {
  std::vector<int> column_of(static_cast<std::size_t>(b_matrix.cols()), -1);
  int touched = 0;
  for (int k = 0; k < b_matrix.outerSize(); ++k) {
    for (Sparse::InnerIterator it(b_matrix, k); it; ++it) {
      if (column_of[static_cast<std::size_t>(it.col())] < 0) column_of[static_cast<std::size_t>(it.col())] = touched++;
    }
  }
  Eigen::MatrixXd bt = Eigen::MatrixXd::Zero(touched, b_matrix.rows());
  for (int k = 0; k < b_matrix.outerSize(); ++k) {
    for (Sparse::InnerIterator it(b_matrix, k); it; ++it) bt(column_of[static_cast<std::size_t>(it.col())], it.row()) = it.value();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(bt);
  qr.setThreshold(threshold);
  std::vector<int> rows;
  for (Eigen::Index k = 0; k < qr.rank(); ++k) rows.push_back(qr.colsPermutation().indices()[k]);
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace

ConstrainedSolution constrained_minimum(const Sparse& a, const Eigen::MatrixXd& x0, const Sparse& b_matrix,
                                        const Eigen::MatrixXd& b, const ConstraintTolerances& tolerances,
                                        const std::function<std::string(int)>& describe) {
  if (x0.rows() != a.cols()) throw Error(ErrorCode::kInvalidArgument, "constrained_minimum: the matrix sizes disagree");
  return constrained_quadratic_minimum(a, a * x0, b_matrix, b, tolerances, describe);
}

ConstrainedSolution constrained_quadratic_minimum(const Sparse& a, const Eigen::MatrixXd& f, const Sparse& b_matrix,
                                                  const Eigen::MatrixXd& b, const ConstraintTolerances& tolerances,
                                                  const std::function<std::string(int)>& describe) {
  const Eigen::Index n = a.rows();
  if (a.cols() != n || f.rows() != n || b_matrix.cols() != n || b.rows() != b_matrix.rows() || b.cols() != f.cols()) {
    throw Error(ErrorCode::kInvalidArgument, "constrained_minimum: the matrix sizes disagree");
  }
  std::vector<int> rows;
  if (tolerances.dependence > 0.0 && b_matrix.rows() > 0) {
    rows = independent_rows(b_matrix, tolerances.dependence);
  } else {
    for (int r = 0; r < b_matrix.rows(); ++r) rows.push_back(r);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  // KKT = [A Br^T; Br 0].
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < a.outerSize(); ++k) {
    for (Sparse::InnerIterator it(a, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  }
  Eigen::SparseMatrix<double, Eigen::RowMajor> br = b_matrix;
  Eigen::MatrixXd rhs(n + m, f.cols());
  rhs.topRows(n) = f;
  for (Eigen::Index r = 0; r < m; ++r) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(br, rows[static_cast<std::size_t>(r)]); it; ++it) {
      t.emplace_back(n + r, it.col(), it.value());
      t.emplace_back(it.col(), n + r, it.value());
    }
    rhs.row(n + r) = b.row(rows[static_cast<std::size_t>(r)]);
  }
  Sparse kkt(n + m, n + m);
  kkt.setFromTriplets(t.begin(), t.end());
  kkt.makeCompressed();
  Eigen::SparseLU<Sparse, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(kkt);
  if (lu.info() != Eigen::Success) singular(fmt::format("constraints: the KKT system ({} unknowns, {} constraints) is singular", n, m));
  const Eigen::MatrixXd solution = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !solution.allFinite()) singular("constraints: the KKT solve failed");

  ConstrainedSolution out;
  out.x = solution.topRows(n);
  out.dropped = static_cast<int>(b_matrix.rows() - m);
  if (b_matrix.rows() > 0) {
    const Eigen::MatrixXd r = b_matrix * out.x - b;
    const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
    Eigen::Index worst_row = 0, worst_col = 0;
    out.residual = r.cwiseAbs().maxCoeff(&worst_row, &worst_col);
    if (out.residual > tolerances.residual * scale) {
      singular(fmt::format("constraints are inconsistent: {} is off by {:.3g} ({} of {} constraints were implied by "
                           "the others)",
                           describe(static_cast<int>(worst_row)), out.residual, out.dropped, b_matrix.rows()));
    }
  }
  return out;
}

}  // namespace brep::connect
