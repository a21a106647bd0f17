#include "connect/blend_optimization.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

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

// The energy to minimise over the unknowns, 1/2 x^T A x - f^T x. Every blend has the same basis
// on [0, 1]^2: one local energy matrix (dense, 4 x rows square) added in blend by blend. A is
// the whole energy's; f takes, for the shape energy, its entries between an unknown and a fixed
// control point (the fixed rows do not move) and the spring's pull towards x0, and for the
// displacement energy all of it towards x0.
struct BlendEnergy {
  Eigen::SparseMatrix<double> matrix;
  Eigen::MatrixXd linear;
};

BlendEnergy blend_energy(const BlendNet& initial, const Unknowns& x, const Eigen::MatrixXd& x0, const EnergyWeights& weights,
                         EnergyTarget target) {
  const int rows = initial.rows(), inner = x.inner(), n = x.count();
  const geom::NurbsSurface basis = initial.piece(0);
  const Eigen::MatrixXd full = thin_plate_matrix(basis, weights);
  const Eigen::MatrixXd shape =
      thin_plate_matrix(basis, {.bending = weights.bending, .stretching = weights.stretching, .spring = 0.0});
  const bool of_shape = target == EnergyTarget::kShape;
  const Eigen::MatrixXd towards_x0 = of_shape ? Eigen::MatrixXd(full - shape) : full;
  // Unknown (c, r) meets only (c + dc, r') for |dc| <= 3 (a blend spans four columns): its row
  // of A is a band of 7 x inner slots.
  const int local = 4 * rows, slots = 7 * inner;
  std::vector<double> band(static_cast<std::size_t>(n) * static_cast<std::size_t>(slots), 0.0);
  BlendEnergy out{.matrix = Eigen::SparseMatrix<double>(n, n), .linear = Eigen::MatrixXd::Zero(n, 3)};
  // The local matrix's entries between free rows, with the band slot each goes to: the same for
  // every blend.
  struct Entry {
    int r, slot;
    double value;
  };
  std::vector<Entry> entries_of_free;
  for (int r = 0; r < local; ++r) {
    if (!x.free(r % rows)) continue;
    for (int c = 0; c < local; ++c) {
      if (x.free(c % rows)) entries_of_free.push_back({r, (c / rows - r / rows + 3) * inner + c % rows - 1, full(r, c)});
    }
  }
  Eigen::MatrixXd moving(local, 3), fixed(local, 3);
  std::vector<int> unknown_of(static_cast<std::size_t>(local), -1);
  for (int i = 0; i < initial.pieces(); ++i) {
    for (int r = 0; r < local; ++r) {
      const int row = r % rows, column = 3 * i + r / rows;
      unknown_of[static_cast<std::size_t>(r)] = x.free(row) ? x.of(column, row) : -1;
      moving.row(r) = x.free(row) ? Eigen::RowVector3d(x0.row(x.of(column, row))) : Eigen::RowVector3d::Zero();
      fixed.row(r) = x.free(row) ? Eigen::RowVector3d::Zero() : Eigen::RowVector3d(initial.at(column, row).transpose());
    }
    Eigen::MatrixXd pull = towards_x0 * moving;
    if (of_shape) pull.noalias() -= shape * fixed;
    for (int r = 0; r < local; ++r) {
      if (unknown_of[static_cast<std::size_t>(r)] >= 0) out.linear.row(unknown_of[static_cast<std::size_t>(r)]) += pull.row(r);
    }
    for (const Entry& e : entries_of_free) {
      band[static_cast<std::size_t>(unknown_of[static_cast<std::size_t>(e.r)]) * static_cast<std::size_t>(slots) +
           static_cast<std::size_t>(e.slot)] += e.value;
    }
  }
  // Column by column (A is symmetric: column k is row k), rows in order: the seven neighbouring
  // columns sorted by index (they wrap where the ring closes). On a ring of fewer than 7 columns
  // two of them can be one column: their slots are summed.
  out.matrix.reserve(static_cast<Eigen::Index>(n) * slots);
  std::array<std::pair<int, int>, 7> neighbours;  // (column, dc + 3)
  for (int k = 0; k < n; ++k) {
    const int column = k / inner;
    for (int dc = -3; dc <= 3; ++dc) neighbours[static_cast<std::size_t>(dc + 3)] = {((column + dc) % x.columns + x.columns) % x.columns, dc + 3};
    std::sort(neighbours.begin(), neighbours.end());
    const double* slot = &band[static_cast<std::size_t>(k) * static_cast<std::size_t>(slots)];
    out.matrix.startVec(k);
    for (std::size_t a = 0; a < neighbours.size(); ++a) {
      if (a > 0 && neighbours[a].first == neighbours[a - 1].first) continue;
      for (int row = 1; row <= inner; ++row) {
        double value = 0.0;
        for (std::size_t b = a; b < neighbours.size() && neighbours[b].first == neighbours[a].first; ++b) {
          value += slot[neighbours[b].second * inner + row - 1];
        }
        if (value != 0.0) out.matrix.insertBack(x.of(neighbours[a].first, row), k) = value;
      }
    }
  }
  out.matrix.finalize();
  return out;
}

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
  // Each blend's in parallel, summed in order (the same sum whatever the threads).
  std::vector<double> e(static_cast<std::size_t>(net.pieces()));
  tbb::parallel_for(0, net.pieces(), [&](int i) {
    const geom::NurbsSurface p = net.piece(i);
    Eigen::MatrixXd q(4 * net.rows(), 3);
    for (int c = 0; c < 4; ++c) {
      for (int l = 0; l < net.rows(); ++l) q.row(c * net.rows() + l) = p.control_point(c, l).transpose();
    }
    e[static_cast<std::size_t>(i)] = thin_plate_energy(a, q);
  });
  return std::accumulate(e.begin(), e.end(), 0.0);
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
  BlendEnergy energy = blend_energy(initial, x, x0, weights, target);
  Eigen::SparseMatrix<double>& a = energy.matrix;
  Eigen::MatrixXd& f = energy.linear;
  // The rows next to the curves held to the start's (the faces' cross tangents, interpolated
  // through four points per blend) by a spring kCrossTangentHold times the energy's mean
  // diagonal: G1 is exact only at the blends' corners, and the energy alone bends the cross
  // tangent away between them (0.08 degrees on the example, 0.0006 with the spring).
  const double hold = kCrossTangentHold * a.diagonal().sum() / static_cast<double>(a.rows());
  std::vector<int> held;
  for (int c = 0; c < x.columns; ++c) {
    for (int l : {1, x.inner()}) held.push_back(x.of(c, l));
  }
  for (int k : held) {
    a.coeffRef(k, k) += hold;
    f.row(k) += hold * x0.row(k);
  }

  // Constraints, with what each is (named only when one fails: thousands of names formatted
  // would cost more than the solve's checks).
  struct Condition {
    bool c1;
    int piece_or_side, row;  // C1: blend j and row l; G1: face side
    double t;                // G1: the curve parameter
  };
  std::vector<Eigen::Triplet<double>> b;
  std::vector<Vec3> rhs;
  std::vector<Condition> conditions;
  auto add = [&](std::initializer_list<std::pair<int, double>> terms, const Vec3& value, const Condition& condition) {
    for (auto [k, coefficient] : terms) b.emplace_back(static_cast<int>(rhs.size()), k, coefficient);
    rhs.push_back(value);
    conditions.push_back(condition);
  };
  auto name = [&](int r) {
    const Condition& c = conditions[static_cast<std::size_t>(r)];
    return c.c1 ? fmt::format("interior C1 between blends {} and {} at row {}",
                              (c.piece_or_side + initial.pieces() - 1) % initial.pieces(), c.piece_or_side, c.row)
                : fmt::format("G1 to face {} at t = {:.4g}", c.piece_or_side, c.t);
  };
  const double across = 3.0 * initial.spans_v();  // d/dv at v = 0 is 3 spans_v (Q1 - Q0)
  for (int j = 0; j < initial.pieces(); ++j) {
    const int c = 3 * j;
    for (int l = 1; l <= x.inner(); ++l) {
      add({{x.of(c - 1, l), 1.0}, {x.of(c + 1, l), 1.0}, {x.of(c, l), -2.0}}, Vec3::Zero(),
          {.c1 = true, .piece_or_side = j, .row = l, .t = 0.0});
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
          {.c1 = false, .piece_or_side = side, .row = row, .t = g1_at[k]});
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
                                    name);
  // The displacement's energy, the hold left out.
  const Eigen::MatrixXd moved = s.x - x0;
  double held_energy = 0.0;
  for (int k : held) held_energy += 0.5 * hold * moved.row(k).squaredNorm();
  OptimizedBlends out{.net = initial, .energy = thin_plate_energy(a, moved) - held_energy, .unknowns = x.count(),
                      .constraints = static_cast<int>(rhs.size()), .residual = s.residual};
  for (int c = 0; c < x.columns; ++c) {
    for (int l = 1; l <= x.inner(); ++l) out.net.at(c, l) = s.x.row(x.of(c, l)).transpose();
  }
  return out;
}

}  // namespace brep::connect
