#pragma once
// The smallest energy change under linear constraints, by Lagrange multipliers (the smooth-
// connection seed, section 8): x minimising 1/2 (x - x0)^T A (x - x0) subject to B x = b, as the
// sparse KKT system [A B^T; B 0] [x; lambda] = [A x0; b], one column per coordinate.
//
// Constraints that the others imply (the same condition reached twice, as fixed rows and C1
// conditions along them are) would make the system singular: a column-pivoting QR of B^T (dense,
// over the unknowns the constraints touch) finds them, they are left out, and the solution is
// checked against every constraint, the dropped ones included. One that is not met is
// inconsistent: an error names it.
//
// Where the constraints allow it they are eliminated instead (the null-space method, the same
// minimum): rows with one unknown fix it and every other row has an unknown of its own, in no
// other row, to be solved for (the connection's G1 and C1 conditions are of that kind). What is
// left is unconstrained and positive definite, half the size of the KKT system, and goes to a
// sparse Cholesky instead of an LU; such rows are independent, so none is dropped.

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace brep::connect {

struct ConstrainedSolution {
  Eigen::MatrixXd x;
  int dropped = 0;          // constraints implied by the others
  double residual = 0.0;    // max |B x - b| over every constraint and column
};

struct ConstraintTolerances {
  // QR pivots below this x the largest: the constraint is implied; 0 when the caller knows
  // its constraints are independent (the check is a dense QR).
  double dependence = 1e-10;
  double residual = 1e-9;     // the largest |B x - b| accepted, relative to max(1, |b|)
  // Solving a constraint for one of its unknowns (below) needs that coefficient to be at least
  // this x the row's largest.
  double smallest_pivot = 1e-3;
};

// A: n x n, symmetric, positive definite on the null space of B; x0: n x k; B: m x n; b: m x k.
// `describe(row)` names a constraint for errors. Throws brep::Error (kSingular) when the system cannot be solved or a
// constraint is inconsistent.
ConstrainedSolution constrained_minimum(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& x0,
                                        const Eigen::SparseMatrix<double>& b_matrix, const Eigen::MatrixXd& b,
                                        const ConstraintTolerances& tolerances,
                                        const std::function<std::string(int)>& describe);

// The same for min 1/2 x^T A x - f^T x (constrained_minimum is f = A x0).
ConstrainedSolution constrained_quadratic_minimum(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& f,
                                                  const Eigen::SparseMatrix<double>& b_matrix, const Eigen::MatrixXd& b,
                                                  const ConstraintTolerances& tolerances,
                                                  const std::function<std::string(int)>& describe);

// The same system prepared for many right-hand sides: A and B known first, f and b later (the
// connection's blends: the energy and the constraints' pattern depend only on how many blends
// there are, their geometry only on the curves). Where the constraints can be eliminated the
// energy on what they leave free is factored here, and each solve is a pair of triangular
// solves; else each solve is the KKT system's. Throws brep::Error (kSingular) where the energy
// is singular on what the constraints leave free.
class PreparedMinimum {
 public:
  // A and B by value: kept (moved in where the caller has no more use for them).
  PreparedMinimum(Eigen::SparseMatrix<double> a, Eigen::SparseMatrix<double> b_matrix, const ConstraintTolerances& tolerances);
  ~PreparedMinimum();
  PreparedMinimum(PreparedMinimum&&) noexcept;
  PreparedMinimum& operator=(PreparedMinimum&&) noexcept;  // a moved-from one is not to be used

  const Eigen::SparseMatrix<double>& energy() const;  // A

  // f: n x k, b: m x k; checked and named as constrained_minimum.
  ConstrainedSolution solve(const Eigen::MatrixXd& f, const Eigen::MatrixXd& b,
                            const std::function<std::string(int)>& describe) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brep::connect
