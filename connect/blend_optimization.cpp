#include "connect/blend_optimization.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"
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
// displacement energy all of it towards x0. A depends on the layout only, f on the geometry.
struct LocalEnergy {
  Eigen::MatrixXd full, shape, towards_x0;
  bool of_shape = false;
};

LocalEnergy local_energy(const BlendNet& layout, const EnergyWeights& weights, EnergyTarget target) {
  const geom::NurbsSurface basis = layout.piece(0);
  LocalEnergy out;
  out.full = thin_plate_matrix(basis, weights);
  out.shape = thin_plate_matrix(basis, weights.of_shape());
  out.of_shape = target == EnergyTarget::kShape;
  out.towards_x0 = out.of_shape ? Eigen::MatrixXd(out.full - out.shape) : out.full;
  return out;
}

Eigen::SparseMatrix<double> energy_matrix(const Unknowns& x, int pieces, const LocalEnergy& e) {
  const int rows = x.rows, inner = x.inner(), n = x.count();
  // Unknown (c, r) meets only (c + dc, r') for |dc| <= 3 (a blend spans four columns): its row
  // of A is a band of 7 x inner slots.
  const int local = 4 * rows, slots = 7 * inner;
  std::vector<double> band(static_cast<std::size_t>(n) * static_cast<std::size_t>(slots), 0.0);
  // The local matrix's entries between free rows, with the blend's column (0 to 3) and row of
  // the unknown and the band slot each goes to: the same for every blend.
  struct Entry {
    int column, row, slot;
    double value;
  };
  std::vector<Entry> entries_of_free;
  for (int r = 0; r < local; ++r) {
    if (!x.free(r % rows)) continue;
    for (int c = 0; c < local; ++c) {
      if (x.free(c % rows)) {
        entries_of_free.push_back({r / rows, r % rows - 1, (c / rows - r / rows + 3) * inner + c % rows - 1, e.full(r, c)});
      }
    }
  }
  for (int i = 0; i < pieces; ++i) {
    std::array<std::size_t, 4> first{};  // each of the blend's columns' first slot
    for (int c = 0; c < 4; ++c) first[static_cast<std::size_t>(c)] = static_cast<std::size_t>(x.of(3 * i + c, 1)) * slots;
    for (const Entry& entry : entries_of_free) {
      band[first[static_cast<std::size_t>(entry.column)] + static_cast<std::size_t>(entry.row * slots + entry.slot)] += entry.value;
    }
  }
  // Column by column (A is symmetric: column k is row k), rows in order: the seven neighbouring
  // columns sorted by index (they wrap where the ring closes). On a ring of fewer than 7 columns
  // two of them can be one column: their slots are summed.
  Eigen::SparseMatrix<double> out(n, n);
  out.reserve(static_cast<Eigen::Index>(n) * slots);
  std::array<std::pair<int, int>, 7> neighbours;  // (column, dc + 3)
  for (int column = 0; column < x.columns; ++column) {
    for (int dc = -3; dc <= 3; ++dc) neighbours[static_cast<std::size_t>(dc + 3)] = {((column + dc) % x.columns + x.columns) % x.columns, dc + 3};
    std::sort(neighbours.begin(), neighbours.end());
    for (int k = column * inner; k < (column + 1) * inner; ++k) {
      const double* slot = &band[static_cast<std::size_t>(k) * static_cast<std::size_t>(slots)];
      out.startVec(k);
      for (std::size_t a = 0; a < neighbours.size(); ++a) {
        if (a > 0 && neighbours[a].first == neighbours[a - 1].first) continue;
        for (int row = 0; row < inner; ++row) {
          double value = 0.0;
          for (std::size_t b = a; b < neighbours.size() && neighbours[b].first == neighbours[a].first; ++b) {
            value += slot[neighbours[b].second * inner + row];
          }
          if (value != 0.0) out.insertBack(neighbours[a].first * inner + row, k) = value;
        }
      }
    }
  }
  out.finalize();
  return out;
}

Eigen::MatrixXd energy_linear(const Unknowns& x, const BlendNet& initial, const Eigen::MatrixXd& x0, const LocalEnergy& e) {
  const int rows = x.rows, local = 4 * rows;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.count(), 3);
  Eigen::MatrixXd moving(local, 3), fixed(local, 3), pull(local, 3);
  for (int i = 0; i < initial.pieces(); ++i) {
    for (int r = 0; r < local; ++r) {
      const int row = r % rows, column = 3 * i + r / rows;
      moving.row(r) = x.free(row) ? Eigen::RowVector3d(x0.row(x.of(column, row))) : Eigen::RowVector3d::Zero();
      fixed.row(r) = x.free(row) ? Eigen::RowVector3d::Zero() : Eigen::RowVector3d(initial.at(column, row).transpose());
    }
    // Small products, summed coefficient by coefficient (a general product's blocking costs
    // more than these sizes).
    pull.noalias() = e.towards_x0.lazyProduct(moving);
    if (e.of_shape) pull.noalias() -= e.shape.lazyProduct(fixed);
    for (int r = 0; r < local; ++r) {
      if (x.free(r % rows)) out.row(x.of(3 * i + r / rows, r % rows)) += pull.row(r);
    }
  }
  return out;
}

// What a constraint is (named only when one fails: thousands of names formatted would cost
// more than the solve's checks).
struct Condition {
  bool c1;
  int piece_or_side, row;  // C1: blend j and row l; G1: face side
  double t;                // G1: the curve parameter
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
  const Eigen::SparseMatrix<double> a = thin_plate_matrix(net.piece(0), weights.of_shape());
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

struct BlendSystem::Impl {
  int pieces = 0, spans_v = 0;
  Unknowns x;
  LocalEnergy local;
  double hold = 0.0;
  std::vector<int> held;
  std::vector<double> g1_at;
  std::vector<Condition> conditions;  // C1 rows, then G1 rows (g1_at by side)
  std::optional<PreparedMinimum> prepared;  // over the energy, the hold included

  std::string name(int r) const {
    const Condition& c = conditions[static_cast<std::size_t>(r)];
    return c.c1 ? fmt::format("interior C1 between blends {} and {} at row {}", (c.piece_or_side + pieces - 1) % pieces,
                              c.piece_or_side, c.row)
                : fmt::format("G1 to face {} at t = {:.4g}", c.piece_or_side, c.t);
  }
};

BlendSystem::BlendSystem(int segments, int spans_v, const EnergyWeights& weights, EnergyTarget target)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const BlendNet layout(kBlendsPerSegment * segments, spans_v);
  m.pieces = layout.pieces();
  m.spans_v = spans_v;
  m.x = Unknowns{layout.columns(), layout.rows()};
  const Unknowns& x = m.x;
  m.local = local_energy(layout, weights, target);
  Eigen::SparseMatrix<double> a = energy_matrix(x, m.pieces, m.local);
  // The rows next to the curves held to the start's (the faces' cross tangents, interpolated
  // through four points per blend) by a spring kCrossTangentHold times the energy's mean
  // diagonal: G1 is exact only at the blends' corners, and the energy alone bends the cross
  // tangent away between them (0.08 degrees on the example, 0.0006 with the spring).
  m.hold = kCrossTangentHold * a.diagonal().sum() / static_cast<double>(a.rows());
  for (int c = 0; c < x.columns; ++c) {
    for (int l : {1, x.inner()}) m.held.push_back(x.of(c, l));
  }
  for (int k : m.held) a.coeffRef(k, k) += m.hold;

  std::vector<Eigen::Triplet<double>> t;
  auto add = [&](std::initializer_list<std::pair<int, double>> terms, const Condition& condition) {
    for (auto [k, coefficient] : terms) t.emplace_back(static_cast<int>(m.conditions.size()), k, coefficient);
    m.conditions.push_back(condition);
  };
  for (int j = 0; j < m.pieces; ++j) {
    const int c = 3 * j;
    for (int l = 1; l <= x.inner(); ++l) {
      add({{x.of(c - 1, l), 1.0}, {x.of(c + 1, l), 1.0}, {x.of(c, l), -2.0}}, {.c1 = true, .piece_or_side = j, .row = l, .t = 0.0});
    }
  }
  // G1 where the seed puts it: at the images of the boundary control points of every segment's
  // blend, u = 0, 1/3, 2/3 of segment i (its end is the next one's start): the first column of
  // each of its three blends.
  m.g1_at = g1_constraint_parameters(segments);
  for (std::size_t k = 0; k < m.g1_at.size(); ++k) {
    for (int side = 0; side < 2; ++side) {
      const int row = side == 0 ? 1 : x.rows - 2;
      add({{x.of(3 * static_cast<int>(k), row), 1.0}}, {.c1 = false, .piece_or_side = side, .row = row, .t = m.g1_at[k]});
    }
  }
  Eigen::SparseMatrix<double> b(static_cast<Eigen::Index>(m.conditions.size()), x.count());
  b.setFromTriplets(t.begin(), t.end());
  // Per segment and outer inner row: 9 unknowns against 3 G1 and 3 C1 rows (three blends per
  // segment); independent for any curves, so the dense rank test is skipped and the residual
  // check of every solve stands guard.
  m.prepared.emplace(std::move(a), std::move(b), ConstraintTolerances{.dependence = 0.0, .residual = 1e-9});
}

BlendSystem::~BlendSystem() = default;
BlendSystem::BlendSystem(BlendSystem&&) noexcept = default;
BlendSystem& BlendSystem::operator=(BlendSystem&&) noexcept = default;

int BlendSystem::pieces() const { return impl_->pieces; }
int BlendSystem::spans_v() const { return impl_->spans_v; }

OptimizedBlends BlendSystem::optimize(const BlendNet& initial, const ConnectionCurves& curves,
                                      const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension) const {
  const Impl& m = *impl_;
  const Unknowns& x = m.x;
  if (initial.pieces() != m.pieces || initial.spans_v() != m.spans_v || curves.segments * kBlendsPerSegment != m.pieces) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("blend optimisation: a system for {} blends of {} spans given {} blends of {} spans on {} segments",
                            m.pieces, m.spans_v, initial.pieces(), initial.spans_v(), curves.segments));
  }
  BlendNet start = initial;
  const BlendThirds thirds = blend_thirds(curves, bases);
  set_boundary_tangents(start, thirds, tension);
  Eigen::MatrixXd x0(x.count(), 3);
  for (int c = 0; c < x.columns; ++c) {
    for (int l = 1; l <= x.inner(); ++l) x0.row(x.of(c, l)) = start.at(c, l).transpose();
  }
  Eigen::MatrixXd f = energy_linear(x, initial, x0, m.local);
  for (int k : m.held) f.row(k) += m.hold * x0.row(k);
  // The constraints' right-hand sides, in their rows' order: C1 rows zero, then G1.
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m.conditions.size()), 3);
  const double across = 3.0 * initial.spans_v();  // d/dv at v = 0 is 3 spans_v (Q1 - Q0)
  Eigen::Index r = static_cast<Eigen::Index>(m.pieces) * x.inner();
  for (std::size_t k = 0; k < m.g1_at.size(); ++k) {
    for (int side = 0; side < 2; ++side, ++r) {
      const int edge = side == 0 ? 0 : x.rows - 1;
      // g1_at[k] = k / 3: the thirds' 3k-th.
      const Vec3& v = thirds.derivatives[static_cast<std::size_t>(side)][3 * k];
      const double w = side == 0 ? tension.w1 : tension.w2;
      b.row(r) = (initial.at(3 * static_cast<int>(k), edge) + w / across * v).transpose();
    }
  }
  // The coordinates are independent: each solved, and its displacement's energy taken, on its
  // own thread (the prepared system is only read).
  std::array<ConstrainedSolution, 3> solved;
  std::array<double, 3> energy{};
  tbb::parallel_for(0, 3, [&](int c) {
    const std::size_t k = static_cast<std::size_t>(c);
    solved[k] = m.prepared->solve(f.col(c), b.col(c), [&](int row) { return m.name(row); });
    energy[k] = thin_plate_energy(m.prepared->energy(), solved[k].x - x0.col(c));
  });
  Eigen::MatrixXd optimal(x0.rows(), 3);
  double residual = 0.0;
  for (int c = 0; c < 3; ++c) {
    optimal.col(c) = solved[static_cast<std::size_t>(c)].x.col(0);
    residual = std::max(residual, solved[static_cast<std::size_t>(c)].residual);
  }
  // The displacement's energy, the hold left out.
  const Eigen::MatrixXd moved = optimal - x0;
  double held_energy = 0.0;
  for (int k : m.held) held_energy += 0.5 * m.hold * moved.row(k).squaredNorm();
  OptimizedBlends out{.net = initial, .energy = energy[0] + energy[1] + energy[2] - held_energy,
                      .unknowns = x.count(), .constraints = static_cast<int>(m.conditions.size()), .residual = residual};
  for (int c = 0; c < x.columns; ++c) {
    for (int l = 1; l <= x.inner(); ++l) out.net.at(c, l) = optimal.row(x.of(c, l)).transpose();
  }
  return out;
}

OptimizedBlends optimize_blends(const BlendNet& initial, const ConnectionCurves& curves,
                                const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension,
                                const EnergyWeights& weights, EnergyTarget target) {
  return BlendSystem(curves.segments, initial.spans_v(), weights, target).optimize(initial, curves, bases, tension);
}

}  // namespace brep::connect
