#include "geom/detail/collocation.hpp"

#include <cmath>
#include <optional>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

namespace {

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
    if (!(std::abs(pivot) > 1e-14)) return std::nullopt;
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
  if (wrap == 0) {
    if (std::optional<Eigen::MatrixXd> x = solve_banded(entries, unknowns, degree, values)) return *x;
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
