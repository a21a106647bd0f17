#include "connect/thin_plate.hpp"

#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/rational_basis.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_vector.hpp"

namespace brep::connect {

Eigen::SparseMatrix<double> thin_plate_matrix(const geom::NurbsSurface& s, const EnergyWeights& w) {
  if (!(w.bending >= 0.0 && w.stretching >= 0.0 && w.spring >= 0.0) ||
      w.bending + w.stretching + w.spring <= 0.0) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("thin-plate weights {}, {}, {}: each must be non-negative and one positive", w.bending,
                            w.stretching, w.spring));
  }
  const int p = s.degree_u(), q = s.degree_v();
  const geom::QuadratureRule rule = geom::gauss_legendre(std::max(p, q) + 2);
  const std::vector<double> bu = geom::interior_breaks(s.knots_u(), p);
  const std::vector<double> bv = geom::interior_breaks(s.knots_v(), q);
  std::vector<double> us{s.first_u()}, vs{s.first_v()};
  us.insert(us.end(), bu.begin(), bu.end());
  us.push_back(s.last_u());
  vs.insert(vs.end(), bv.begin(), bv.end());
  vs.push_back(s.last_v());

  const int n = s.count_u() * s.count_v();
  Eigen::MatrixXd local;
  std::vector<Eigen::Triplet<double>> triplets;
  for (std::size_t a = 0; a + 1 < us.size(); ++a) {
    for (std::size_t b = 0; b + 1 < vs.size(); ++b) {
      // One knot span at a time: its (p+1)(q+1) basis functions in a dense block.
      std::vector<int> index;
      const double du = us[a + 1] - us[a], dv = vs[b + 1] - vs[b];
      for (std::size_t gi = 0; gi < rule.nodes.size(); ++gi) {
        for (std::size_t gj = 0; gj < rule.nodes.size(); ++gj) {
          const double u = us[a] + du * rule.nodes[gi], v = vs[b] + dv * rule.nodes[gj];
          const double weight = rule.weights[gi] * rule.weights[gj] * du * dv;
          const RationalBasis r = rational_basis(s, u, v);
          const Eigen::Index m = static_cast<Eigen::Index>(r.index.size());
          if (index.empty()) {
            index = r.index;
            local = Eigen::MatrixXd::Zero(m, m);
          }
          for (Eigen::Index x = 0; x < m; ++x) {
            for (Eigen::Index y = 0; y < m; ++y) {
              const std::size_t i = static_cast<std::size_t>(x), j = static_cast<std::size_t>(y);
              const double bend = r.uu[i] * r.uu[j] + r.vv[i] * r.vv[j] + r.uv[i] * r.uv[j] +
                                  0.5 * (r.uu[i] * r.vv[j] + r.vv[i] * r.uu[j]);
              const double stretch = r.u[i] * r.u[j] + r.v[i] * r.v[j] + 0.5 * (r.u[i] * r.v[j] + r.v[i] * r.u[j]);
              local(x, y) += weight * (w.bending * bend + w.stretching * stretch + w.spring * r.value[i] * r.value[j]);
            }
          }
        }
      }
      for (std::size_t x = 0; x < index.size(); ++x) {
        for (std::size_t y = 0; y < index.size(); ++y) {
          triplets.emplace_back(index[x], index[y], local(static_cast<Eigen::Index>(x), static_cast<Eigen::Index>(y)));
        }
      }
    }
  }
  Eigen::SparseMatrix<double> out(n, n);
  out.setFromTriplets(triplets.begin(), triplets.end());
  return out;
}

double thin_plate_energy(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& displacement) {
  double e = 0.0;
  for (Eigen::Index c = 0; c < displacement.cols(); ++c) e += displacement.col(c).dot(a * displacement.col(c));
  return 0.5 * e;
}

}  // namespace brep::connect
