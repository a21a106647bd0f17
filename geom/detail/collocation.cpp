#include "geom/detail/collocation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

namespace {

// Pivots below this (basis values are at most 1) end the elimination without pivoting: a band
// that is not totally positive (the periodic one, whose rows need not peak on its diagonal)
// can meet one, and SparseLU, which pivots, takes over.
constexpr double kSmallestPivot = 1e-14;

// Gaussian elimination without pivoting on the band |i - j| <= degree: a collocation matrix
// whose parameters meet Schoenberg-Whitney is totally positive, for which that is stable (de
// Boor), and it is O(n p^2) instead of a general sparse factorisation. Nothing when an entry
// lies outside the band or a pivot vanishes: the caller falls back to SparseLU.
std::optional<Eigen::MatrixXd> solve_banded(const std::vector<Eigen::Triplet<double>>& entries, int n, int degree,
                                            const Eigen::MatrixXd& values) {
  const int width = 2 * degree + 1;
  Eigen::MatrixXd band = Eigen::MatrixXd::Zero(n, width);  // band(i, j - i + degree) = A(i, j)
  for (const Eigen::Triplet<double>& e : entries) {
    const int offset = e.col() - e.row() + degree;
    if (offset < 0 || offset >= width) return std::nullopt;
    band(e.row(), offset) += e.value();
  }
  Eigen::MatrixXd x = values;
  for (int k = 0; k < n; ++k) {
    const double pivot = band(k, degree);
    if (!(std::abs(pivot) > kSmallestPivot)) return std::nullopt;
    for (int i = k + 1; i <= std::min(n - 1, k + degree); ++i) {
      const double factor = band(i, k - i + degree) / pivot;
      if (factor == 0.0) continue;
      for (int j = k; j <= std::min(n - 1, k + degree); ++j) band(i, j - i + degree) -= factor * band(k, j - k + degree);
      x.row(i) -= factor * x.row(k);
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    for (int j = k + 1; j <= std::min(n - 1, k + degree); ++j) x.row(k) -= band(k, j - k + degree) * x.row(j);
    x.row(k) /= band(k, degree);
  }
  if (!x.allFinite()) return std::nullopt;
  return x;
}

// The periodic case: the band plus a few entries in the corners (the columns that wrap), a
// matrix B + U S of low rank 2p at most beyond the band (U the corners' entries by column, S the
// rows of x at those columns). By Woodbury, x = y - Z (I + S Z)^-1 S y with B y = b and B Z = U,
// both through the band. Nothing when B cannot be eliminated on its band or the result does not
// satisfy the whole system (the caller falls back to SparseLU).
std::optional<Eigen::MatrixXd> solve_cyclic_banded(const std::vector<Eigen::Triplet<double>>& given, int n, int degree,
                                                   const Eigen::MatrixXd& values) {
  // A periodic collocation's rows peak off the diagonal (row i at column i + p / 2 or so, as
  // the knots fall): the columns turned round the ring so that each row's largest entry is on
  // the diagonal, where elimination without pivoting is then stable (the largest entry of a
  // B-spline row, 2/3 of it at uniform knots, dominates).
  std::vector<double> largest(static_cast<std::size_t>(n), 0.0);
  std::vector<int> peak(static_cast<std::size_t>(n), 0);
  for (const Eigen::Triplet<double>& e : given) {
    if (std::abs(e.value()) > largest[static_cast<std::size_t>(e.row())]) {
      largest[static_cast<std::size_t>(e.row())] = std::abs(e.value());
      peak[static_cast<std::size_t>(e.row())] = ((e.col() - e.row()) % n + n) % n;
    }
  }
  const int shift = peak[static_cast<std::size_t>(n / 2)];
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(given.size());
  for (const Eigen::Triplet<double>& e : given) entries.emplace_back(e.row(), ((e.col() - shift) % n + n) % n, e.value());
  std::vector<Eigen::Triplet<double>> band;
  std::vector<int> wrapped;  // the corner entries' distinct columns
  std::vector<std::size_t> corner;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    if (std::abs(entries[e].col() - entries[e].row()) <= degree) {
      band.push_back(entries[e]);
      continue;
    }
    corner.push_back(e);
    if (std::find(wrapped.begin(), wrapped.end(), entries[e].col()) == wrapped.end()) wrapped.push_back(entries[e].col());
  }
  const int corners = static_cast<int>(wrapped.size());
  if (corners > 2 * degree || n <= 2 * degree + 1) return std::nullopt;  // not a band closed into a ring
  auto woodbury = [&](const Eigen::MatrixXd& b) -> std::optional<Eigen::MatrixXd> {
    const Eigen::Index columns = b.cols();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, columns + corners);
    rhs.leftCols(columns) = b;
    for (std::size_t e : corner) {
      const int c = static_cast<int>(std::find(wrapped.begin(), wrapped.end(), entries[e].col()) - wrapped.begin());
      rhs(entries[e].row(), columns + c) += entries[e].value();
    }
    const std::optional<Eigen::MatrixXd> solved = solve_banded(band, n, degree, rhs);
    if (!solved) return std::nullopt;
    Eigen::MatrixXd inner = Eigen::MatrixXd::Identity(corners, corners), at_wrapped(corners, columns);
    for (int r = 0; r < corners; ++r) {
      inner.row(r) += solved->row(wrapped[static_cast<std::size_t>(r)]).tail(corners);
      at_wrapped.row(r) = solved->row(wrapped[static_cast<std::size_t>(r)]).head(columns);
    }
    return Eigen::MatrixXd(solved->leftCols(columns) - solved->rightCols(corners) * inner.fullPivLu().solve(at_wrapped));
  };
  auto residual_of = [&](const Eigen::MatrixXd& x) {
    Eigen::MatrixXd r = values;
    for (const Eigen::Triplet<double>& e : entries) r.row(e.row()) -= e.value() * x.row(e.col());
    return r;
  };
  std::optional<Eigen::MatrixXd> x = woodbury(values);
  if (!x) return std::nullopt;
  // Woodbury's correction loses a few digits where SparseLU leaves rounding: refined until the
  // residual is rounding.
  constexpr int kRefinements = 3;
  constexpr double kResidual = 1e-14;  // relative to the largest value
  const double size = values.cwiseAbs().maxCoeff();
  Eigen::MatrixXd r = residual_of(*x);
  for (int round = 0; round < kRefinements && r.cwiseAbs().maxCoeff() > kResidual * size; ++round) {
    const std::optional<Eigen::MatrixXd> dx = woodbury(r);
    if (!dx) return std::nullopt;
    *x += *dx;
    r = residual_of(*x);
  }
  if (!x->allFinite() || r.cwiseAbs().maxCoeff() > kResidual * size) return std::nullopt;
  Eigen::MatrixXd out(n, values.cols());
  for (int j = 0; j < n; ++j) out.row((j + shift) % n) = x->row(j);
  return out;
}

}  // namespace

Eigen::MatrixXd solve_collocation(int degree, const std::vector<double>& knots, const std::vector<double>& params,
                                  const Eigen::MatrixXd& values, int wrap) {
  const int n = static_cast<int>(knots.size()) - degree - 1;
  const int unknowns = wrap > 0 ? wrap : n;
  if (static_cast<int>(params.size()) != unknowns || values.rows() != unknowns) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("collocation: {} parameters and {} values for {} unknowns", params.size(), values.rows(),
                            unknowns));
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(params.size() * static_cast<std::size_t>(degree + 1));
  double basis[kMaxDegree + 1];
  for (int i = 0; i < unknowns; ++i) {
    const int span = find_span(knots, degree, params[static_cast<std::size_t>(i)]);
    basis_functions(knots, span, degree, params[static_cast<std::size_t>(i)], basis);
    for (int j = 0; j <= degree; ++j) {
      const int column = (span - degree + j) % unknowns;
      if (basis[j] != 0.0) entries.emplace_back(i, column, basis[j]);
    }
  }
  if (std::optional<Eigen::MatrixXd> x = wrap == 0 ? solve_banded(entries, unknowns, degree, values)
                                                    : solve_cyclic_banded(entries, unknowns, degree, values)) {
    return *x;
  }
  Eigen::SparseMatrix<double> a(unknowns, unknowns);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success) {
    throw Error(ErrorCode::kSingular,
                "collocation: the parameters do not determine the spline (two parameters in one knot span too "
                "few, or repeated parameters)");
  }
  Eigen::MatrixXd x = lu.solve(values);
  if (lu.info() != Eigen::Success || !x.allFinite()) {
    throw Error(ErrorCode::kSingular, "collocation: the solve failed");
  }
  return x;
}

std::vector<double> greville_abscissae(int degree, const std::vector<double>& knots) {
  const std::size_t n = knots.size() - static_cast<std::size_t>(degree) - 1;
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = 1; k <= degree; ++k) sum += knots[i + static_cast<std::size_t>(k)];
    g[i] = sum / degree;
  }
  return g;
}

}  // namespace brep::geom::detail
