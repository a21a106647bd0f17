#include "connect/base_deformation.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "connect/constrained_minimum.hpp"
#include "connect/rational_basis.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"

namespace brep::connect {

namespace {

using geom::NurbsSurface;
using geom::Vec2;
using geom::Vec3;

Vec2 clamped(const NurbsSurface& s, const Vec2& uv) {
  return Vec2(std::clamp(uv.x(), s.first_u(), s.last_u()), std::clamp(uv.y(), s.first_v(), s.last_v()));
}

Eigen::MatrixXd control_points(const NurbsSurface& s) {
  Eigen::MatrixXd x(s.count_u() * s.count_v(), 3);
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) x.row(i * s.count_v() + j) = s.control_point(i, j).transpose();
  }
  return x;
}

NurbsSurface with_points(const NurbsSurface& s, const Eigen::MatrixXd& x) {
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) {
      points.emplace_back(x.row(i * s.count_v() + j).transpose());
      weights.push_back(s.weight(i, j));
    }
  }
  return NurbsSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(), s.count_u(), s.count_v(), points,
                      s.is_rational() ? weights : std::vector<double>{});
}

// Directions the curve sees this much less than the best-seen one would take their control
// points far away to fit the curve's last rounding errors.
constexpr double kWeak = 1e-4;

struct Gram {
  Eigen::SparseMatrix<double> b;  // orthonormal rows
  Eigen::MatrixXd rhs;
  std::vector<int> rows;          // the eigenvector of each row
  int weak = 0;                   // directions left to the energy
};

// The Celniker-Welch constraints: sum_l (int R_j R_l dt) Q_l = int R_j C dt for every control
// point j whose basis function the curve meets. Gauss-Legendre on quarters of unit parameter
// steps (the integrand has kinks where the curve crosses knot lines).
Gram gram_constraints(const NurbsSurface& s, const geom::NurbsCurve3& c, const geom::NurbsCurve2& d) {
  const geom::QuadratureRule rule = geom::gauss_legendre(6);
  std::map<std::pair<int, int>, double> entries;
  std::map<int, Vec3> rhs;
  const double t0 = c.first_param(), t1 = c.last_param();
  const int pieces = std::max(4, static_cast<int>(std::ceil(4 * (t1 - t0))));
  for (int k = 0; k < pieces; ++k) {
    const double a = t0 + (t1 - t0) * k / pieces, len = (t1 - t0) / pieces;
    for (std::size_t g = 0; g < rule.nodes.size(); ++g) {
      const double t = a + len * rule.nodes[g], w = len * rule.weights[g];
      const Vec2 uv = clamped(s, d.evaluate(t));
      const Vec3 target = c.evaluate(t);
      const RationalBasis r = rational_basis(s, uv.x(), uv.y());
      for (std::size_t x = 0; x < r.index.size(); ++x) {
        if (r.value[x] == 0.0) continue;
        rhs.try_emplace(r.index[x], Vec3::Zero()).first->second += w * r.value[x] * target;
        for (std::size_t y = 0; y < r.index.size(); ++y) entries[{r.index[x], r.index[y]}] += w * r.value[x] * r.value[y];
      }
    }
  }
  // B restricted to the control points the curve meets is symmetric: its eigenvectors give
  // the same conditions as orthonormal rows u_k^T Q = u_k^T b / lambda_k. Directions with
  // lambda_k below kWeak of the largest are combinations of control points the curve hardly
  // sees: the energy, not the curve, decides them.
  std::map<int, int> column_of;
  for (const auto& [j, v] : rhs) column_of.emplace(j, static_cast<int>(column_of.size()));
  const Eigen::Index m = static_cast<Eigen::Index>(column_of.size());
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd moments(m, 3);
  for (const auto& [jl, v] : entries) gram(column_of.at(jl.first), column_of.at(jl.second)) = v;
  for (const auto& [j, v] : rhs) moments.row(column_of.at(j)) = v.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  const double largest = lambda.cwiseAbs().maxCoeff();
  Gram g;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<Eigen::RowVector3d> values;
  for (Eigen::Index k = 0; k < m; ++k) {
    if (!(lambda[k] > kWeak * largest)) continue;
    const Eigen::VectorXd u = eigen.eigenvectors().col(k);
    const int row = static_cast<int>(g.rows.size());
    g.rows.push_back(static_cast<int>(k));
    for (const auto& [j, col] : column_of) {
      if (u[col] != 0.0) t.emplace_back(row, j, u[col]);
    }
    values.push_back(u.transpose() * moments / lambda[k]);
  }
  g.b.resize(static_cast<Eigen::Index>(g.rows.size()), s.count_u() * s.count_v());
  g.b.setFromTriplets(t.begin(), t.end());
  g.rhs.resize(static_cast<Eigen::Index>(g.rows.size()), 3);
  for (std::size_t r = 0; r < values.size(); ++r) g.rhs.row(static_cast<Eigen::Index>(r)) = values[r];
  g.weak = static_cast<int>(m) - static_cast<int>(g.rows.size());
  return g;
}

struct Gap {
  double largest = 0.0;
  std::set<double> refine_u, refine_v;  // midpoints of the spans where it is too large
};

Gap measure_gap(const NurbsSurface& s, const geom::NurbsCurve3& c, const geom::NurbsCurve2& d, int per_span,
                double tolerance) {
  Gap g;
  const int n = std::max(8, static_cast<int>(std::ceil(per_span * (c.last_param() - c.first_param()))));
  for (int k = 0; k <= n; ++k) {
    const double t = c.first_param() + (c.last_param() - c.first_param()) * k / n;
    const Vec2 uv = clamped(s, d.evaluate(t));
    const double e = (s.evaluate(uv.x(), uv.y()) - c.evaluate(t)).norm();
    g.largest = std::max(g.largest, e);
    if (e <= tolerance) continue;
    const int su = geom::find_span(s.knots_u(), s.degree_u(), uv.x());
    const int sv = geom::find_span(s.knots_v(), s.degree_v(), uv.y());
    g.refine_u.insert(0.5 * (s.knots_u()[static_cast<std::size_t>(su)] + s.knots_u()[static_cast<std::size_t>(su) + 1]));
    g.refine_v.insert(0.5 * (s.knots_v()[static_cast<std::size_t>(sv)] + s.knots_v()[static_cast<std::size_t>(sv) + 1]));
  }
  return g;
}

double largest_displacement(const NurbsSurface& original, const NurbsSurface& deformed) {
  double m = 0.0;
  const int n = 48;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      const double u = original.first_u() + (original.last_u() - original.first_u()) * a / n;
      const double v = original.first_v() + (original.last_v() - original.first_v()) * b / n;
      m = std::max(m, (original.evaluate(u, v) - deformed.evaluate(u, v)).norm());
    }
  }
  return m;
}

}  // namespace

DeformedBase deform_to_contain(const NurbsSurface& surface, const geom::NurbsCurve3& curve,
                               const geom::NurbsCurve2& domain_curve, const DeformationOptions& options) {
  NurbsSurface refined = surface;
  DeformedBase out{.surface = surface};
  for (int round = 0;; ++round) {
    const Eigen::SparseMatrix<double> a = thin_plate_matrix(refined, options.weights);
    const Gram g = gram_constraints(refined, curve, domain_curve);
    const Eigen::MatrixXd x0 = control_points(refined);
    const ConstrainedSolution solved =
        constrained_minimum(a, x0, g.b, g.rhs, {.dependence = 0.0, .residual = 1e-9}, [&](int row) {
          return fmt::format("the curve-on-surface condition along eigenvector {}", g.rows[static_cast<std::size_t>(row)]);
        });
    out.surface = with_points(refined, solved.x);
    out.energy = thin_plate_energy(a, solved.x - x0);
    out.dropped_constraints = solved.dropped + g.weak;
    out.refinements = round;
    const Gap gap = measure_gap(out.surface, curve, domain_curve, options.samples_per_span, options.tolerance);
    out.gap = gap.largest;
    if (gap.largest <= options.tolerance || round >= options.max_refinements) break;
    const std::vector<double> ku(gap.refine_u.begin(), gap.refine_u.end());
    const std::vector<double> kv(gap.refine_v.begin(), gap.refine_v.end());
    refined = geom::refine_knots(geom::refine_knots(refined, geom::Direction::kU, ku), geom::Direction::kV, kv);
  }
  out.displacement = largest_displacement(surface, out.surface);
  return out;
}

}  // namespace brep::connect
