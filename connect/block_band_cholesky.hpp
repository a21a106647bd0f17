#pragma once
// Cholesky factorisation of a symmetric positive definite matrix over a control net, in dense
// blocks of one net row each. Energies and conditions on a degree-p net couple a row of control
// points only with the p rows on either side, so the matrix is block-banded and so is its factor;
// dense blocks go at the speed of Eigen's matrix products, several times a simplicial sparse
// factorisation's on the same band (which also fills it). Rows may differ in size: a deformation
// confined to the control points near a curve keeps only those of each net row.
//
// A band whose block rows repeat (the same blocks row after row, as a ring's energy where every
// blend is alike) has a factor whose rows converge to a fixed row, fast where the energy decays
// along the ring (to rounding in about a dozen rows on the blends' ring). A row of the factor
// depends only on its row of the matrix and the width rows of the factor above it: once width
// consecutive rows (at least one), each of a repeating row of the matrix, have each matched the
// row before them within `repeat_tolerance`, the rest of that run of repeating rows is copied,
// not computed, and those rows solve by products with their pivot block's inverse. Consecutive
// rows are compared, not rows and the fixed row: on a band whose factor converges slowly (by a
// factor rho a row) the copies can be tolerance / (1 - rho) off it, which the blends' ring
// (rho about 0.05) keeps at rounding.

#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace brep::connect {

// Two factor rows closer than this (the largest entry difference relative to the largest entry)
// are taken as the fixed row: a few units of rounding.
constexpr double kFactorRowRepeat = 4e-16;

class BlockBandCholesky {
 public:
  // Writes block A(i, j), i - width <= j <= i, into `block` (sized and zeroed).
  using BlockFill = std::function<void(int i, int j, Eigen::Ref<Eigen::MatrixXd> block)>;

  // `a`: n x n, unknowns numbered block row by block row, `sizes` the rows' sizes (summing to
  // n; a row may be empty); only the lower block band is read, its width taken from the entries.
  BlockBandCholesky(const Eigen::SparseMatrix<double>& a, const std::vector<int>& sizes,
                    double repeat_tolerance = kFactorRowRepeat);
  // The lower band given block by block, `width` blocks wide (rows of size 0 are not allowed).
  BlockBandCholesky(const std::vector<int>& sizes, int width, const BlockFill& fill,
                    double repeat_tolerance = kFactorRowRepeat);

  // `repeat_tolerance` 0 leaves the rows uncompared (a band known not to repeat).

  // False when a pivot block is not positive definite (to rounding): nothing can be solved.
  bool ok() const { return ok_; }
  int bandwidth() const { return width_; }  // in blocks
  int copied_rows() const { return copied_; }  // rows of the factor copied from the fixed row

  // A^-1 b, b with n rows and any number of columns.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  using Block = Eigen::Map<Eigen::MatrixXd>;
  using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i * (width_ + 1) + (i - j)); }
  int size(int i) const { return start_[static_cast<std::size_t>(i) + 1] - start_[static_cast<std::size_t>(i)]; }
  Block factor(int i, int j) { return {storage_.data() + offset_[index(i, j)], size(i), size(j)}; }
  ConstBlock factor(int i, int j) const { return {storage_.data() + offset_[index(i, j)], size(i), size(j)}; }
  void set_sizes(const std::vector<int>& sizes);
  void allocate();
  bool repeats(int i, const std::vector<Eigen::MatrixXd>& previous_row) const;
  void factorize(double repeat_tolerance);

  int rows_ = 0, width_ = 0, copied_ = 0;
  std::vector<int> start_;  // first unknown of each block row, and n at the end
  bool ok_ = false;
  // L(i, j) for i - width <= j <= i, row by row, each column-major at its offset in one array
  // (blocks of a few dozen entries each: one allocation, not one per block).
  std::vector<double> storage_;
  std::vector<std::size_t> offset_;
  // For each row copied from a run's fixed row (and that row), its pivot's inverse in
  // `inverses_`; -1 for rows computed.
  std::vector<int> inverse_of_;
  std::vector<Eigen::MatrixXd> inverses_;
};

}  // namespace brep::connect
