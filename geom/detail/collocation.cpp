#include "geom/detail/collocation.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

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
