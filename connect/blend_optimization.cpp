#include "connect/blend_optimization.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/block_band_cholesky.hpp"
#include "connect/folded_ring.hpp"

namespace brep::connect {

namespace {

using geom::Vec3;

// The energies of one blend over its 4 x rows control points (column by column): every blend
// has the same basis on [0, 1]^2. `full` is what is minimised; for the shape target the part
// between an unknown and a curve's point pulls the unknowns (the curves do not move), and the
// rest (`towards_x0`, the spring) pulls them towards the start; for the displacement target all
// of it pulls towards the start.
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

// The constraints solved, boundary by boundary. Blend j spans columns 3j .. 3j + 3 of the ring
// (3j + 3 is blend j + 1's first). Its first column's rows 1 and inner are fixed by G1 (g_j, one
// per side), its other inner rows follow from C1 (the mean of the columns either side); C1 at
// rows 1 and inner then fixes column 3j + 1 there (2 g_j less column 3j - 1). What is left, the
// unknowns y_j of boundary j: column 3j - 1 at every inner row and column 3j + 1 at rows 2 ..
// inner - 1, 2 inner - 2 of them. Blend j's inner points are then the same linear map of y_j,
// y_j+1 and g_j, g_j+1 for every j: the energy is one local matrix added around the ring, and
// the ring's matrix couples neighbouring boundaries only.
struct BlendLayout {
  int rows = 0, inner = 0;
  int own() const { return 2 * inner - 2; }
  // Blend-local indices: inner point (column c of 4, row l in 1 .. inner); point of the full
  // local matrix; a curve point (side 0 row 0, side 1 the last row).
  int free_point(int c, int l) const { return c * inner + l - 1; }
  int local_point(int c, int l) const { return c * rows + l; }
  int curve_point(int c, int side) const { return 2 * c + side; }
  // Boundary a's (0: j, 1: j + 1) unknown on the column before it (rows 1 .. inner) or after it
  // (rows 2 .. inner - 1).
  int before(int a, int l) const { return a * own() + l - 1; }
  int after(int a, int l) const { return a * own() + inner + l - 2; }
  int side_of(int l) const { return l == 1 ? 0 : (l == inner ? 1 : -1); }
};

// x_f = T y + G g over blend j's 4 x inner points: y the unknowns of boundaries j and j + 1,
// g = (g_j side 0, side 1, g_j+1 side 0, side 1).
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> blend_map(const BlendLayout& x) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(4 * x.inner, 2 * x.own()), g = Eigen::MatrixXd::Zero(4 * x.inner, 4);
  for (int l = 1; l <= x.inner; ++l) {
    const int side = x.side_of(l);
    // Columns 0 (3j) and 3 (3j + 3): G1 at rows 1 and inner, else the mean either side (C1).
    if (side >= 0) {
      g(x.free_point(0, l), side) = 1.0;
      g(x.free_point(3, l), 2 + side) = 1.0;
      g(x.free_point(1, l), side) = 2.0;  // column 3j + 1 = 2 g_j - column 3j - 1 (C1)
      t(x.free_point(1, l), x.before(0, l)) = -1.0;
    } else {
      t(x.free_point(0, l), x.before(0, l)) = 0.5;
      t(x.free_point(0, l), x.after(0, l)) = 0.5;
      t(x.free_point(1, l), x.after(0, l)) = 1.0;
      t(x.free_point(3, l), x.before(1, l)) = 0.5;
      t(x.free_point(3, l), x.after(1, l)) = 0.5;
    }
    t(x.free_point(2, l), x.before(1, l)) = 1.0;  // column 3j + 2 is the one before boundary j + 1
  }
  return {t, g};
}

// What a constraint is (named only when one fails).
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
  // Every blend's points as three columns of one matrix (column by column, as the matrix
  // numbers them): one product for the whole net.
  const int rows = net.rows();
  Eigen::MatrixXd q(4 * rows, 3 * net.pieces());
  for (int i = 0; i < net.pieces(); ++i) {
    for (int c = 0; c < 4; ++c) {
      for (int l = 0; l < rows; ++l) q.block<1, 3>(c * rows + l, 3 * i) = net.at(3 * i + c, l).transpose();
    }
  }
  return thin_plate_energy(a, q);
}

struct BlendSystem::Impl {
  int pieces = 0, spans_v = 0;
  BlendLayout x;
  Eigen::MatrixXd t, g;   // blend_map
  Eigen::MatrixXd a_ff;   // the energy over a blend's inner points (the displacement's energy)
  // A blend's share of the right-hand side over y_j, y_j+1: from its inner points' start,
  // its curve points, its G1 values.
  Eigen::MatrixXd from_start, from_curves, from_g1;
  std::optional<BlockBandCholesky> factor;  // over y in folded order (folded_ring.hpp), two boundaries a block

  int unknown(int boundary, int k) const { return folded_position(((boundary % pieces) + pieces) % pieces, pieces) * x.own() + k; }
  std::string name(const Condition& c) const {
    return c.c1 ? fmt::format("interior C1 between blends {} and {} at row {}", (c.piece_or_side + pieces - 1) % pieces,
                              c.piece_or_side, c.row)
                : fmt::format("G1 to face {} at t = {:.4g}", c.piece_or_side, c.t);
  }
};

BlendSystem::BlendSystem(int segments, int spans_v, const EnergyWeights& weights, EnergyTarget target, double hold_factor)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const BlendNet layout(kBlendsPerSegment * segments, spans_v);
  m.pieces = layout.pieces();
  m.spans_v = spans_v;
  m.x = BlendLayout{layout.rows(), layout.rows() - 2};
  const BlendLayout& x = m.x;
  const LocalEnergy e = local_energy(layout, weights, target);
  const int n_free = 4 * x.inner;
  Eigen::MatrixXd a_ff(n_free, n_free), w_ff(n_free, n_free), s_fc = Eigen::MatrixXd::Zero(n_free, 8);
  for (int c = 0; c < 4; ++c) {
    for (int l = 1; l <= x.inner; ++l) {
      const int i = x.free_point(c, l), li = x.local_point(c, l);
      for (int d = 0; d < 4; ++d) {
        for (int k = 1; k <= x.inner; ++k) {
          a_ff(i, x.free_point(d, k)) = e.full(li, x.local_point(d, k));
          w_ff(i, x.free_point(d, k)) = e.towards_x0(li, x.local_point(d, k));
        }
        if (e.of_shape) {
          for (int side = 0; side < 2; ++side) s_fc(i, x.curve_point(d, side)) = e.shape(li, x.local_point(d, side == 0 ? 0 : x.rows - 1));
        }
      }
    }
  }
  m.a_ff = a_ff;
  // The rows next to the curves held to the start's (kCrossTangentHold), by a spring relative to
  // the energy's mean diagonal over every inner point of the ring. A blend holds its columns 1
  // and 2 (column 0 is fixed there by G1).
  const double hold = hold_factor * a_ff.diagonal().sum() / (3.0 * x.inner);
  Eigen::MatrixXd held = Eigen::MatrixXd::Zero(n_free, n_free);
  for (int c : {1, 2}) {
    for (int l : {1, x.inner}) held(x.free_point(c, l), x.free_point(c, l)) = hold;
  }
  std::tie(m.t, m.g) = blend_map(x);
  const Eigen::MatrixXd tt = m.t.transpose();
  const Eigen::MatrixXd minimised = a_ff + held;
  m.from_start = tt * (w_ff + held);
  m.from_curves = tt * s_fc;
  m.from_g1 = tt * minimised * m.g;
  const Eigen::MatrixXd k_local = tt * minimised * m.t;
  // The ring's matrix: blend j adds k_local's blocks (a, b) at boundaries (j + a, j + b), so the
  // block between boundaries i and i + d is the sum of those with b - a = d, the same all round.
  const int own = x.own();
  std::array<Eigen::MatrixXd, 3> band;  // d = -1 .. 1
  for (int d = -1; d <= 1; ++d) {
    Eigen::MatrixXd& b = band[static_cast<std::size_t>(d + 1)];
    b = Eigen::MatrixXd::Zero(own, own);
    for (int a = 0; a < 2; ++a) {
      if (a + d >= 0 && a + d < 2) b += k_local.block(a * own, (a + d) * own, own, own);
    }
  }
  // In folded order, two boundaries a block row: neighbours are then at most one block row
  // apart (folded_ring.hpp), so a band one block wide holds every coupling. On a ring of fewer
  // than three boundaries some of the three neighbours are one and their blocks are summed. (The
  // curve fit's ring, whose rows differ, is factored in ring order instead: ring_block_cholesky.hpp;
  // this one's rows repeat, and the band copies them once its factor settles.)
  std::vector<int> boundary_at(static_cast<std::size_t>(m.pieces));
  for (int j = 0; j < m.pieces; ++j) boundary_at[static_cast<std::size_t>(folded_position(j, m.pieces))] = j;
  const std::vector<int> sizes = folded_pair_sizes(m.pieces, own);
  auto fill = [&](int p, int q, Eigen::Ref<Eigen::MatrixXd> block) {
    for (int a = 0; a < block.rows() / own; ++a) {
      for (int b = 0; b < block.cols() / own; ++b) {
        const int i = boundary_at[static_cast<std::size_t>(2 * p + a)], j = boundary_at[static_cast<std::size_t>(2 * q + b)];
        for (int d = -1; d <= 1; ++d) {
          if ((i + d + m.pieces) % m.pieces == j) block.block(a * own, b * own, own, own) += band[static_cast<std::size_t>(d + 1)];
        }
      }
    }
  };
  m.factor.emplace(sizes, 1, fill);
  if (!m.factor->ok()) {
    throw Error(ErrorCode::kSingular,
                fmt::format("blend optimisation: the energy is singular on the {} unknowns the constraints leave free",
                            m.pieces * own));
  }
}

BlendSystem::~BlendSystem() = default;
BlendSystem::BlendSystem(BlendSystem&&) noexcept = default;
BlendSystem& BlendSystem::operator=(BlendSystem&&) noexcept = default;

int BlendSystem::pieces() const { return impl_->pieces; }
int BlendSystem::spans_v() const { return impl_->spans_v; }

OptimizedBlends BlendSystem::optimize(const BlendNet& initial, const ConnectionCurves& curves,
                                      const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension) const {
  if (curves.segments * kBlendsPerSegment != impl_->pieces) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("blend optimisation: a system for {} blends given curves of {} segments",
                                                         impl_->pieces, curves.segments));
  }
  return optimize(initial, blend_thirds(curves, bases), tension);
}

OptimizedBlends BlendSystem::optimize(const BlendNet& initial, const BlendThirds& thirds, const Tension& tension) const {
  const Impl& m = *impl_;
  const BlendLayout& x = m.x;
  const std::size_t thirds_needed = static_cast<std::size_t>(3 * m.pieces) + 1;
  if (initial.pieces() != m.pieces || initial.spans_v() != m.spans_v || thirds.derivatives[0].size() != thirds_needed ||
      thirds.derivatives[1].size() != thirds_needed) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("blend optimisation: a system for {} blends of {} spans given {} blends of {} spans and {} and {} "
                            "derivatives ({} needed)",
                            m.pieces, m.spans_v, initial.pieces(), initial.spans_v(), thirds.derivatives[0].size(),
                            thirds.derivatives[1].size(), thirds_needed));
  }
  BlendNet start = initial;
  set_boundary_tangents(start, thirds, tension);
  // G1 (eq. 18-19): blend j's first column next to each curve, the curve's point plus the
  // tension's share of the face's outward derivative there (d/dv at v = 0 is 3 spans (Q1 - Q0)).
  const double across = 3.0 * initial.spans_v();
  std::array<Eigen::MatrixXd, 2> g1{Eigen::MatrixXd(m.pieces, 3), Eigen::MatrixXd(m.pieces, 3)};
  for (int j = 0; j < m.pieces; ++j) {
    for (int side = 0; side < 2; ++side) {
      const Vec3& v = thirds.derivatives[static_cast<std::size_t>(side)][static_cast<std::size_t>(3 * j)];
      const double w = side == 0 ? tension.w1 : tension.w2;
      g1[static_cast<std::size_t>(side)].row(j) = (initial.at(3 * j, side == 0 ? 0 : x.rows - 1) + w / across * v).transpose();
    }
  }
  // Blend j's points as columns 3j .. 3j + 2 (a coordinate a column) of one matrix per kind:
  // every blend's share of the right-hand side, its points from the unknowns and its energy are
  // then single products with the blends' common matrices. (Gathering and scattering are copies:
  // on one thread, faster than shared between two.)
  const int n = m.pieces;
  auto inner_points = [&](const BlendNet& net) {
    Eigen::MatrixXd q(4 * x.inner, 3 * n);
    for (int j = 0; j < n; ++j) {
      for (int c = 0; c < 4; ++c) {
        for (int l = 1; l <= x.inner; ++l) q.block<1, 3>(x.free_point(c, l), 3 * j) = net.at(3 * j + c, l).transpose();
      }
    }
    return q;
  };
  const Eigen::MatrixXd start_points = inner_points(start);
  // g = (g_j side 0, side 1, g_j+1 side 0, side 1), as blend_map takes them.
  Eigen::MatrixXd g1_points(4, 3 * n);
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < 4; ++k) g1_points.block<1, 3>(k, 3 * j) = g1[static_cast<std::size_t>(k % 2)].row((j + k / 2) % n);
  }
  Eigen::MatrixXd curve_points(8, 3 * n);
  for (int j = 0; j < n; ++j) {
    for (int c = 0; c < 4; ++c) {
      for (int side = 0; side < 2; ++side) {
        curve_points.block<1, 3>(x.curve_point(c, side), 3 * j) = initial.at(3 * j + c, side == 0 ? 0 : x.rows - 1).transpose();
      }
    }
  }
  const Eigen::MatrixXd shares = m.from_start * start_points - m.from_curves * curve_points - m.from_g1 * g1_points;
  const int own = x.own();
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n) * own, 3);
  for (int j = 0; j < n; ++j) {
    for (int a = 0; a < 2; ++a) rhs.middleRows(m.unknown(j + a, 0), own) += shares.block(a * own, 3 * j, own, 3);
  }
  const Eigen::MatrixXd y = m.factor->solve(rhs);
  if (!y.allFinite()) throw Error(ErrorCode::kSingular, "blend optimisation: the solve on the free unknowns failed");
  OptimizedBlends out{.net = initial, .energy = 0.0, .unknowns = 3 * n * x.inner,
                      .constraints = n * (x.inner + 2), .residual = 0.0};
  Eigen::MatrixXd around(2 * own, 3 * n);
  for (int j = 0; j < n; ++j) {
    for (int a = 0; a < 2; ++a) around.block(a * own, 3 * j, own, 3) = y.middleRows(m.unknown(j + a, 0), own);
  }
  const Eigen::MatrixXd solved = m.t * around + m.g * g1_points;
  // Each blend writes its first three columns.
  for (int j = 0; j < n; ++j) {
    for (int c = 0; c < 3; ++c) {
      for (int l = 1; l <= x.inner; ++l) out.net.at(3 * j + c, l) = solved.block<1, 3>(x.free_point(c, l), 3 * j).transpose();
    }
  }
  // Every constraint checked on the net itself.
  double scale = 1.0;
  for (const Eigen::MatrixXd& g : g1) scale = std::max(scale, g.cwiseAbs().maxCoeff());
  std::optional<Condition> worst;
  auto check = [&](double off, const Condition& c) {
    if (off > out.residual) {
      out.residual = off;
      worst = c;
    }
  };
  for (int j = 0; j < m.pieces; ++j) {
    const int c = 3 * j;
    for (int l = 1; l <= x.inner; ++l) {
      const Vec3 jump = out.net.at((c + 3 * m.pieces - 1) % (3 * m.pieces), l) + out.net.at(c + 1, l) - 2.0 * out.net.at(c, l);
      check(jump.cwiseAbs().maxCoeff(), {.c1 = true, .piece_or_side = j, .row = l, .t = 0.0});
    }
    for (int side = 0; side < 2; ++side) {
      const Vec3 off = out.net.at(c, side == 0 ? 1 : x.inner) - g1[static_cast<std::size_t>(side)].row(j).transpose();
      check(off.cwiseAbs().maxCoeff(), {.c1 = false, .piece_or_side = side, .row = 0, .t = j / 3.0});
    }
  }
  // The displacement's energy: 1/2 the sum over blends and coordinates of d^T A d.
  const Eigen::MatrixXd moved = inner_points(out.net) - start_points;
  out.energy = thin_plate_energy(m.a_ff, moved);
  constexpr double kResidual = 1e-9;  // relative to max(1, |b|)
  if (worst && out.residual > kResidual * scale) {
    throw Error(ErrorCode::kSingular, fmt::format("blend optimisation: constraints are inconsistent: {} is off by {:.3g}",
                                                  m.name(*worst), out.residual));
  }
  return out;
}

OptimizedBlends optimize_blends(const BlendNet& initial, const ConnectionCurves& curves,
                                const std::array<geom::NurbsSurface, 2>& bases, const Tension& tension,
                                const EnergyWeights& weights, EnergyTarget target) {
  return BlendSystem(curves.segments, initial.spans_v(), weights, target).optimize(initial, curves, bases, tension);
}

}  // namespace brep::connect
