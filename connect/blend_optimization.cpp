#include "connect/blend_optimization.hpp"

#include <fmt/format.h>

#include "connect/constrained_minimum.hpp"

namespace brep::connect {

namespace {

using geom::Vec3;

// The spring on the rows next to the curves, relative to the energy's mean diagonal: strong
// enough to keep G1 between the corners near the interpolated tangents, weak enough that the
// constraints stay well conditioned (1e3 costs a factor 10 in the G1 and C1 residuals).
constexpr double kCrossTangentHold = 100.0;

// Unknown k = column * inner + (row - 1), inner = rows - 2.
struct Unknowns {
  int columns = 0, rows = 0;
  int inner() const { return rows - 2; }
  int count() const { return columns * inner(); }
  int of(int column, int row) const { return (((column % columns) + columns) % columns) * inner() + row - 1; }
  bool free(int row) const { return row >= 1 && row <= rows - 2; }
};

}  // namespace

std::vector<double> g1_constraint_parameters(int segments) {
  std::vector<double> t;
  for (int i = 0; i < segments; ++i) {
    for (int k = 0; k < 3; ++k) t.push_back(i + k / 3.0);
  }
  return t;
}

double shape_energy(const BlendNet& net, const EnergyWeights& weights) {
  const Eigen::SparseMatrix<double> a =
      thin_plate_matrix(net.piece(0), {.bending = weights.bending, .stretching = weights.stretching, .spring = 0.0});
  double e = 0.0;
  for (int i = 0; i < net.pieces(); ++i) {
    const geom::NurbsSurface p = net.piece(i);
    Eigen::MatrixXd q(4 * net.rows(), 3);
    for (int c = 0; c < 4; ++c) {
      for (int l = 0; l < net.rows(); ++l) q.row(c * net.rows() + l) = p.control_point(c, l).transpose();
    }
    e += thin_plate_energy(a, q);
  }
  return e;
}

OptimizedBlends optimize_blends(const BlendNet& initial, const ConnectionCurves& curves,
                                const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension,
                                const EnergyWeights& weights, EnergyTarget target) {
  const int rows = initial.rows();
  const Unknowns x{initial.columns(), rows};
  BlendNet start = initial;
  set_boundary_tangents(start, curves, bases, tension);
  Eigen::MatrixXd x0(x.count(), 3);
  for (int c = 0; c < x.columns; ++c) {
    for (int l = 1; l <= x.inner(); ++l) x0.row(x.of(c, l)) = start.at(c, l).transpose();
  }
  // Every blend has the same basis on [0, 1]^2: one local energy matrix (dense, 4 x rows
  // square), scattered blend by blend in one pass. The matrix is the whole energy's over the
  // unknowns; the linear term takes, for the shape energy, its entries between an unknown and
  // a fixed control point (the fixed rows do not move) and the spring's pull towards x0, and
  // for the displacement energy all of it towards x0.
  const geom::NurbsSurface basis = initial.piece(0);
  const Eigen::MatrixXd full = thin_plate_matrix(basis, weights);
  const Eigen::MatrixXd shape =
      thin_plate_matrix(basis, {.bending = weights.bending, .stretching = weights.stretching, .spring = 0.0});
  const bool of_shape = target == EnergyTarget::kShape;
  const Eigen::MatrixXd towards_x0 = of_shape ? Eigen::MatrixXd(full - shape) : full;
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(x.count(), 3);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(initial.pieces() * full.size()));
  for (int i = 0; i < initial.pieces(); ++i) {
    for (Eigen::Index r = 0; r < full.rows(); ++r) {
      const int ra = static_cast<int>(r) % rows, ca = 3 * i + static_cast<int>(r) / rows;
      if (!x.free(ra)) continue;
      const int unknown = x.of(ca, ra);
      for (Eigen::Index c = 0; c < full.cols(); ++c) {
        const int rb = static_cast<int>(c) % rows, cb = 3 * i + static_cast<int>(c) / rows;
        if (x.free(rb)) {
          if (full(r, c) != 0.0) t.emplace_back(unknown, x.of(cb, rb), full(r, c));
          f.row(unknown) += towards_x0(r, c) * x0.row(x.of(cb, rb));
        } else if (of_shape) {
          f.row(unknown) -= shape(r, c) * initial.at(cb, rb).transpose();
        }
      }
    }
  }
  Eigen::SparseMatrix<double> a(x.count(), x.count());
  a.setFromTriplets(t.begin(), t.end());
  const Eigen::SparseMatrix<double> displacement = a;
  {
    // The rows next to the curves held to the start's (the faces' cross tangents, interpolated
    // through four points per blend) by a spring kCrossTangentHold times the energy's mean
    // diagonal: G1 is exact only at the blends' corners, and the energy alone bends the cross
    // tangent away between them (0.08 degrees on the example, 0.0006 with the spring).
    const double mu = kCrossTangentHold * a.diagonal().sum() / static_cast<double>(a.rows());
    std::vector<Eigen::Triplet<double>> hold;
    for (int c = 0; c < x.columns; ++c) {
      for (int l : {1, x.inner()}) hold.emplace_back(x.of(c, l), x.of(c, l), mu);
    }
    Eigen::SparseMatrix<double> d(x.count(), x.count());
    d.setFromTriplets(hold.begin(), hold.end());
    a += d;
    f += d * x0;
  }

  // Constraints, with a name for each.
  std::vector<Eigen::Triplet<double>> b;
  std::vector<Vec3> rhs;
  std::vector<std::string> names;
  auto add = [&](std::vector<std::pair<int, double>> terms, const Vec3& value, std::string name) {
    for (auto [k, coefficient] : terms) b.emplace_back(static_cast<int>(rhs.size()), k, coefficient);
    rhs.push_back(value);
    names.push_back(std::move(name));
  };
  const double across = 3.0 * initial.spans_v();  // d/dv at v = 0 is 3 spans_v (Q1 - Q0)
  for (int j = 0; j < initial.pieces(); ++j) {
    const int c = 3 * j;
    for (int l = 1; l <= x.inner(); ++l) {
      add({{x.of(c - 1, l), 1.0}, {x.of(c + 1, l), 1.0}, {x.of(c, l), -2.0}}, Vec3::Zero(),
          fmt::format("interior C1 between blends {} and {} at row {}", (j + initial.pieces() - 1) % initial.pieces(), j, l));
    }
  }
  // G1 where the seed puts it: at the images of the boundary control points of every segment's
  // blend, u = 0, 1/3, 2/3 of segment i (its end is the next one's start): the first column of
  // each of its three blends.
  const std::vector<double> g1_at = g1_constraint_parameters(curves.segments);
  for (std::size_t k = 0; k < g1_at.size(); ++k) {
    const int column = 3 * static_cast<int>(k);
    for (int side = 0; side < 2; ++side) {
      const int row = side == 0 ? 1 : rows - 2, edge = side == 0 ? 0 : rows - 1;
      const Vec3 v = outward_derivative(bases[static_cast<std::size_t>(side)], curves.base[static_cast<std::size_t>(side)], g1_at[k]);
      const double w = side == 0 ? tension.w1 : tension.w2;
      add({{x.of(column, row), 1.0}}, initial.at(column, edge) + w / across * v,
          fmt::format("G1 to face {} at t = {:.4g}", side, g1_at[k]));
    }
  }
  Eigen::SparseMatrix<double> bm(static_cast<Eigen::Index>(rhs.size()), x.count());
  bm.setFromTriplets(b.begin(), b.end());
  Eigen::MatrixXd bv(static_cast<Eigen::Index>(rhs.size()), 3);
  for (std::size_t r = 0; r < rhs.size(); ++r) bv.row(static_cast<Eigen::Index>(r)) = rhs[r].transpose();
  // Per segment and outer inner row: 9 unknowns against 3 G1 and 3 C1 rows (three blends per
  // segment); independent for any curves, so the dense rank test is skipped and the residual
  // check below stands guard.
  const ConstrainedSolution s =
      constrained_quadratic_minimum(a, f, bm, bv, {.dependence = 0.0, .residual = 1e-9},
                                    [&](int r) { return names[static_cast<std::size_t>(r)]; });
  OptimizedBlends out{.net = initial, .energy = thin_plate_energy(displacement, s.x - x0), .unknowns = x.count(),
                      .constraints = static_cast<int>(rhs.size()), .residual = s.residual};
  for (int c = 0; c < x.columns; ++c) {
    for (int l = 1; l <= x.inner(); ++l) out.net.at(c, l) = s.x.row(x.of(c, l)).transpose();
  }
  return out;
}

}  // namespace brep::connect
