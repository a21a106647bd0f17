#include "connect/constrained_minimum.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/OrderingMethods>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/cuthill_mckee_ordering.hpp"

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

// The KKT system [A Br^T; Br 0] [x; lambda] = [f; b] over the independent rows Br of B (all of
// them when `dependence` is 0), by sparse LU; x and the number of rows left out.
std::pair<Eigen::MatrixXd, int> kkt_minimum(const Sparse& a, const Eigen::MatrixXd& f, const Sparse& b_matrix,
                                            const Eigen::MatrixXd& b, double dependence) {
  const Eigen::Index n = a.rows();
  std::vector<int> rows;
  if (dependence > 0.0 && b_matrix.rows() > 0) {
    rows = independent_rows(b_matrix, dependence);
  } else {
    for (int r = 0; r < b_matrix.rows(); ++r) rows.push_back(r);
  }
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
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
  return {solution.topRows(n), static_cast<int>(b_matrix.rows() - m)};
}

// x = map y + offset b over the unknowns y the constraints leave free, b the constraints'
// right-hand sides.
struct Elimination {
  Sparse map;
  Sparse offset;
};

// The constraints solved for an unknown each, where their pattern allows it: a row with one
// unknown fixes it, and every other row is solved for an unknown of its own (in no other row,
// not fixed; the largest such coefficient). Rows of that pattern are independent by
// construction. None when a row has no unknown of its own, an unknown is fixed twice, or a
// pivot is below `smallest_pivot` x its row's largest coefficient.
std::optional<Elimination> eliminate(const Sparse& b_matrix, double smallest_pivot) {
  const Eigen::Index n = b_matrix.cols();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = b_matrix;
  using RowIterator = Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator;
  std::vector<int> uses(static_cast<std::size_t>(n), 0), fixed_by(static_cast<std::size_t>(n), -1);
  std::vector<int> pivot_of(static_cast<std::size_t>(rows.rows()), -1);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (RowIterator it(rows, r); it; ++it) {
      if (it.value() != 0.0) ++uses[static_cast<std::size_t>(it.col())];
    }
  }
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    int count = 0, only = -1;
    for (RowIterator it(rows, r); it; ++it) {
      if (it.value() != 0.0) ++count, only = static_cast<int>(it.col());
    }
    if (count == 0) return std::nullopt;
    if (count == 1) {
      if (fixed_by[static_cast<std::size_t>(only)] >= 0) return std::nullopt;
      fixed_by[static_cast<std::size_t>(only)] = static_cast<int>(r);
    }
  }
  std::vector<char> pivot(static_cast<std::size_t>(n), 0);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    double largest = 0.0, best = 0.0;
    int chosen = -1;
    for (RowIterator it(rows, r); it; ++it) {
      const std::size_t k = static_cast<std::size_t>(it.col());
      largest = std::max(largest, std::abs(it.value()));
      if (fixed_by[k] == static_cast<int>(r)) chosen = -2;  // the row fixing k
      if (chosen != -2 && uses[k] == 1 && fixed_by[k] < 0 && std::abs(it.value()) > best) {
        best = std::abs(it.value());
        chosen = static_cast<int>(k);
      }
    }
    if (chosen == -2) continue;
    if (chosen < 0 || best < smallest_pivot * largest) return std::nullopt;
    pivot_of[static_cast<std::size_t>(r)] = chosen;
    pivot[static_cast<std::size_t>(chosen)] = 1;
  }
  std::vector<int> free_index(static_cast<std::size_t>(n), -1);
  int free_count = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (fixed_by[static_cast<std::size_t>(k)] < 0 && !pivot[static_cast<std::size_t>(k)]) free_index[static_cast<std::size_t>(k)] = free_count++;
  }
  Elimination out{.map = Sparse(n, free_count), .offset = Sparse(n, rows.rows())};
  std::vector<Eigen::Triplet<double>> t, o;
  for (Eigen::Index k = 0; k < n; ++k) {
    const int y = free_index[static_cast<std::size_t>(k)];
    if (y >= 0) t.emplace_back(k, y, 1.0);
    const int r = fixed_by[static_cast<std::size_t>(k)];
    if (r >= 0) o.emplace_back(k, r, 1.0 / rows.coeff(r, k));
  }
  // A pivot's row holds, besides it, only free and fixed unknowns (pivots are their rows' own).
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    const int p = pivot_of[static_cast<std::size_t>(r)];
    if (p < 0) continue;
    const double c = rows.coeff(r, p);
    o.emplace_back(p, r, 1.0 / c);
    for (RowIterator it(rows, r); it; ++it) {
      const std::size_t k = static_cast<std::size_t>(it.col());
      if (static_cast<int>(k) == p || it.value() == 0.0) continue;
      if (free_index[k] >= 0) {
        t.emplace_back(p, free_index[k], -it.value() / c);
      } else {
        const int fixing = fixed_by[k];
        o.emplace_back(p, fixing, -it.value() / c / rows.coeff(fixing, static_cast<Eigen::Index>(k)));
      }
    }
  }
  out.map.setFromTriplets(t.begin(), t.end());
  out.offset.setFromTriplets(o.begin(), o.end());
  return out;
}

// M^T A M, a column at a time through a dense accumulator: M is mostly the identity's columns
// (a few unknowns solved for), so each column of the product gathers a few of A's; Eigen's
// general product (two passes, each sorting) took as long as the factorisation.
Sparse reduced_matrix(const Sparse& a, const Sparse& m) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = m;
  const Eigen::Index n = m.cols();
  Sparse out(n, n);
  // About A's own count (M mostly selects): reserved, or the fill reallocates as it grows.
  out.reserve(a.nonZeros());
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<int> touched;
  for (Eigen::Index q = 0; q < n; ++q) {
    touched.clear();
    for (Sparse::InnerIterator mq(m, q); mq; ++mq) {
      for (Sparse::InnerIterator ai(a, mq.row()); ai; ++ai) {
        const double aq = ai.value() * mq.value();
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator mp(rows, ai.row()); mp; ++mp) {
          const std::size_t p = static_cast<std::size_t>(mp.col());
          if (!seen[p]) {
            seen[p] = 1;
            touched.push_back(static_cast<int>(p));
          }
          sum[p] += mp.value() * aq;
        }
      }
    }
    std::sort(touched.begin(), touched.end());
    out.startVec(q);
    for (int p : touched) {
      out.insertBack(p, q) = sum[static_cast<std::size_t>(p)];
      sum[static_cast<std::size_t>(p)] = 0.0;
      seen[static_cast<std::size_t>(p)] = 0;
    }
  }
  out.finalize();
  return out;
}

}  // namespace

struct PreparedMinimum::Impl {
  Sparse a, b_matrix;
  ConstraintTolerances tolerances;
  // Where the constraints are eliminated: the map, M^T, and the factored energy on y.
  std::optional<Elimination> elimination;
  Sparse map_t;
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower, CuthillMcKeeOrdering> factor;
};

PreparedMinimum::PreparedMinimum(Sparse a, Sparse b_matrix, const ConstraintTolerances& tolerances)
    : impl_(std::make_unique<Impl>()) {
  if (a.rows() != a.cols() || b_matrix.cols() != a.rows()) {
    throw Error(ErrorCode::kInvalidArgument, "constrained_minimum: the matrix sizes disagree");
  }
  impl_->a = std::move(a);
  impl_->b_matrix = std::move(b_matrix);
  impl_->tolerances = tolerances;
  if (impl_->b_matrix.rows() > 0) impl_->elimination = eliminate(impl_->b_matrix, tolerances.smallest_pivot);
  if (!impl_->elimination) return;
  impl_->map_t = impl_->elimination->map.transpose();
  impl_->factor.compute(reduced_matrix(impl_->a, impl_->elimination->map));
  if (impl_->factor.info() != Eigen::Success) {
    singular(fmt::format("constraints: the energy is singular on the {} unknowns they leave free",
                         impl_->elimination->map.cols()));
  }
}

PreparedMinimum::~PreparedMinimum() = default;
PreparedMinimum::PreparedMinimum(PreparedMinimum&&) noexcept = default;
PreparedMinimum& PreparedMinimum::operator=(PreparedMinimum&&) noexcept = default;

const Sparse& PreparedMinimum::energy() const { return impl_->a; }

ConstrainedSolution PreparedMinimum::solve(const Eigen::MatrixXd& f, const Eigen::MatrixXd& b,
                                           const std::function<std::string(int)>& describe) const {
  const Impl& m = *impl_;
  if (f.rows() != m.a.rows() || b.rows() != m.b_matrix.rows() || b.cols() != f.cols()) {
    throw Error(ErrorCode::kInvalidArgument, "constrained_minimum: the matrix sizes disagree");
  }
  ConstrainedSolution out;
  if (m.elimination) {
    // min 1/2 x^T A x - f^T x over x = map y + offset b.
    const Eigen::MatrixXd offset = m.elimination->offset * b;
    const Eigen::MatrixXd y = m.factor.solve(m.map_t * (f - m.a * offset));
    if (m.factor.info() != Eigen::Success || !y.allFinite()) singular("constraints: the solve on the free unknowns failed");
    out.x = m.elimination->map * y + offset;
  } else {
    std::tie(out.x, out.dropped) = kkt_minimum(m.a, f, m.b_matrix, b, m.tolerances.dependence);
  }
  if (m.b_matrix.rows() > 0) {
    const Eigen::MatrixXd r = m.b_matrix * out.x - b;
    const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
    Eigen::Index worst_row = 0, worst_col = 0;
    out.residual = r.cwiseAbs().maxCoeff(&worst_row, &worst_col);
    if (out.residual > m.tolerances.residual * scale) {
      singular(fmt::format("constraints are inconsistent: {} is off by {:.3g} ({} of {} constraints were implied by "
                           "the others)",
                           describe(static_cast<int>(worst_row)), out.residual, out.dropped, m.b_matrix.rows()));
    }
  }
  return out;
}

ConstrainedSolution constrained_minimum(const Sparse& a, const Eigen::MatrixXd& x0, const Sparse& b_matrix,
                                        const Eigen::MatrixXd& b, const ConstraintTolerances& tolerances,
                                        const std::function<std::string(int)>& describe) {
  if (x0.rows() != a.cols()) throw Error(ErrorCode::kInvalidArgument, "constrained_minimum: the matrix sizes disagree");
  return constrained_quadratic_minimum(a, a * x0, b_matrix, b, tolerances, describe);
}

ConstrainedSolution constrained_quadratic_minimum(const Sparse& a, const Eigen::MatrixXd& f, const Sparse& b_matrix,
                                                  const Eigen::MatrixXd& b, const ConstraintTolerances& tolerances,
                                                  const std::function<std::string(int)>& describe) {
  return PreparedMinimum(a, b_matrix, tolerances).solve(f, b, describe);
}

}  // namespace brep::connect
