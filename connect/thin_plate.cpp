#include "connect/thin_plate.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/rational_basis.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_vector.hpp"

namespace brep::connect {

namespace {

// m[a][b](i, k) = int N_i^(a) N_k^(b) over the domain of one direction, a, b <= 2 (banded).
using Moments = std::array<std::array<Eigen::MatrixXd, 3>, 3>;

Moments moments_1d(const std::vector<double>& knots, int degree, int count) {
  Moments m;
  for (auto& row : m) {
    for (Eigen::MatrixXd& x : row) x = Eigen::MatrixXd::Zero(count, count);
  }
  const geom::QuadratureRule rule = geom::gauss_legendre(degree + 2);
  std::vector<double> n(static_cast<std::size_t>(3 * (degree + 1)));
  for (int span = degree; span < count; ++span) {
    const double a = knots[static_cast<std::size_t>(span)], b = knots[static_cast<std::size_t>(span) + 1];
    if (!(b > a)) continue;
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      const double u = a + (b - a) * rule.nodes[g], w = (b - a) * rule.weights[g];
      geom::basis_derivatives(knots, span, degree, u, 2, n.data());
      for (int x = 0; x <= degree; ++x) {
        for (int y = 0; y <= degree; ++y) {
          for (int da = 0; da < 3; ++da) {
            for (int db = 0; db < 3; ++db) {
              m[static_cast<std::size_t>(da)][static_cast<std::size_t>(db)](span - degree + x, span - degree + y) +=
                  w * n[static_cast<std::size_t>(da * (degree + 1) + x)] * n[static_cast<std::size_t>(db * (degree + 1) + y)];
            }
          }
        }
      }
    }
  }
  return m;
}

// A polynomial surface's basis is a tensor product: every entry is a sum of products of 1D
// moments, no 2D quadrature needed. Grouped by the u moment, the energy's terms are seven
// products U_t(i, k) V_t(j, l):
//   bending u22 v00 + u00 v22 + u11 v11 + (u20 v02 + u02 v20) / 2,
//   stretching u11 v00 + u00 v11 + (u10 v01 + u01 v10) / 2, spring u00 v00.
constexpr int kTerms = 7;

// The seven factors of one direction for every pair (i, k), |i - k| <= degree, at
// ((k * (2 degree + 1)) + i - k + degree) * kTerms: the u side's plain moments, the v side's
// combined with the weights.
std::vector<double> factors(const Moments& m, int count, int degree, const EnergyWeights* w) {
  const int width = 2 * degree + 1;
  std::vector<double> out(static_cast<std::size_t>(count) * width * kTerms, 0.0);
  for (int k = 0; k < count; ++k) {
    for (int i = std::max(0, k - degree); i <= std::min(count - 1, k + degree); ++i) {
      auto at = [&](int a, int b) { return m[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)](i, k); };
      double* f = &out[(static_cast<std::size_t>(k) * width + static_cast<std::size_t>(i - k + degree)) * kTerms];
      if (!w) {
        const double u[kTerms] = {at(0, 0), at(2, 2), at(1, 1), at(2, 0), at(0, 2), at(1, 0), at(0, 1)};
        std::copy(u, u + kTerms, f);
        continue;
      }
      const double v[kTerms] = {w->bending * at(2, 2) + w->stretching * at(1, 1) + w->spring * at(0, 0),
                                w->bending * at(0, 0),
                                w->bending * at(1, 1) + w->stretching * at(0, 0),
                                0.5 * w->bending * at(0, 2),
                                0.5 * w->bending * at(2, 0),
                                0.5 * w->stretching * at(0, 1),
                                0.5 * w->stretching * at(1, 0)};
      std::copy(v, v + kTerms, f);
    }
  }
  return out;
}

Eigen::SparseMatrix<double> tensor_matrix(const geom::NurbsSurface& s, const EnergyWeights& w, const std::vector<char>* columns) {
  const int cu = s.count_u(), cv = s.count_v(), p = s.degree_u(), q = s.degree_v();
  const std::vector<double> fu = factors(moments_1d(s.knots_u(), p, cu), cu, p, nullptr);
  const std::vector<double> fv = factors(moments_1d(s.knots_v(), q, cv), cv, q, &w);
  const int wu = 2 * p + 1, wv = 2 * q + 1;
  // Filled column by column, rows in order: no triplets to sort.
  Eigen::SparseMatrix<double> out(cu * cv, cu * cv);
  out.reserve(static_cast<Eigen::Index>(cu) * cv * wu * wv);
  for (int k = 0; k < cu; ++k) {
    for (int l = 0; l < cv; ++l) {
      out.startVec(k * cv + l);
      if (columns && !(*columns)[static_cast<std::size_t>(k * cv + l)]) continue;
      for (int i = std::max(0, k - p); i <= std::min(cu - 1, k + p); ++i) {
        const double* u = &fu[(static_cast<std::size_t>(k) * wu + static_cast<std::size_t>(i - k + p)) * kTerms];
        for (int j = std::max(0, l - q); j <= std::min(cv - 1, l + q); ++j) {
          const double* v = &fv[(static_cast<std::size_t>(l) * wv + static_cast<std::size_t>(j - l + q)) * kTerms];
          double value = 0.0;
          for (int t = 0; t < kTerms; ++t) value += u[t] * v[t];
          if (value != 0.0) out.insertBack(i * cv + j, k * cv + l) = value;
        }
      }
    }
  }
  out.finalize();
  return out;
}

}  // namespace

Eigen::SparseMatrix<double> thin_plate_matrix(const geom::NurbsSurface& s, const EnergyWeights& w,
                                              const std::vector<char>* columns) {
  if (!(w.bending >= 0.0 && w.stretching >= 0.0 && w.spring >= 0.0) ||
      w.bending + w.stretching + w.spring <= 0.0) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("thin-plate weights {}, {}, {}: each must be non-negative and one positive", w.bending,
                            w.stretching, w.spring));
  }
  if (columns && columns->size() != static_cast<std::size_t>(s.count_u()) * static_cast<std::size_t>(s.count_v())) {
    throw Error(ErrorCode::kInvalidArgument, "thin-plate matrix: the column flags do not match the control net");
  }
  if (!s.is_rational()) return tensor_matrix(s, w, columns);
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
  RationalBasis r;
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
          rational_basis(s, u, v, r);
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

}  // namespace brep::connect
