// Smooth connection (connect/): connection curves on both faces, aligned; base surfaces
// deformed to hold them; the connection surface pseudo-G1 to both and C1 inside; bad input
// refused with a clear error.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/user_trimming.hpp"
#include "brep/validity.hpp"
#include "connect/base_deformation.hpp"
#include "connect/blend_optimization.hpp"
#include "connect/block_band_cholesky.hpp"
#include "connect/connect.hpp"
#include "connect/connection_curves.hpp"
#include "connect/constrained_minimum.hpp"
#include "connect/cuthill_mckee_ordering.hpp"
#include "connect/curve_fit_to_face.hpp"
#include "connect/parallel_tasks.hpp"
#include "connect/ring_block_cholesky.hpp"
#include "connect/thin_plate.hpp"
#include "geom/bounding_box.hpp"
#include "geom/circle.hpp"
#include "geom/extrusion.hpp"
#include "geom/interpolation.hpp"
#include "geom/knot_vector.hpp"
#include "geom/reparametrization.hpp"
#include "geom/segment_distance.hpp"

namespace brep::connect {
namespace {

using geom::NurbsSurface;
using geom::Vec2;
using geom::Vec3;
constexpr double kPi = std::numbers::pi;

// A bicubic sheet over [-2, 2]^2: z = height + bend (x^2 - y^2) / 4, tilted by `tilt` about x.
NurbsSurface sheet(double height, double bend, double tilt) {
  const int n = 7;
  std::vector<double> knots{-2, -2, -2, -2, -1, 0, 1, 2, 2, 2, 2};
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -2 + 4.0 * i / (n - 1), y = -2 + 4.0 * j / (n - 1);
      const double z = height + bend * (x * x - y * y) / 4;
      points.emplace_back(x, y * std::cos(tilt) - z * std::sin(tilt), y * std::sin(tilt) + z * std::cos(tilt));
    }
  }
  return NurbsSurface(3, 3, knots, knots, n, n, points);
}

// A lake: a circle of `count` vertices about c, clockwise (the kept region, outside, on the left).
std::vector<Vec2> lake(const Vec2& c, double r, int count) {
  std::vector<Vec2> p;
  for (int k = 0; k < count; ++k) p.push_back(c + r * Vec2(std::cos(-2 * kPi * k / count), std::sin(-2 * kPi * k / count)));
  p.push_back(p.front());
  return p;
}

BaseFace lower() { return {.surface = sheet(0.0, 0.3, 0.0), .reversed = false, .polygon = lake(Vec2(0.1, 0), 1.0, 24)}; }
// Faces down, towards the lower one.
BaseFace upper() { return {.surface = sheet(3.0, -0.2, 0.2), .reversed = true, .polygon = lake(Vec2(0, 0.2), 0.7, 17)}; }

TEST(ConnectionCurves, AlignedPointsLieOnTheirSurfacesAndAreCloseEnough) {
  const double eps = 0.2;
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = eps});
  ASSERT_GE(c.segments, 4);
  for (int k = 0; k < 2; ++k) {
    const CurveOnBase& b = c.base[static_cast<std::size_t>(k)];
    const NurbsSurface s = k == 0 ? lower().surface : upper().surface;
    ASSERT_EQ(static_cast<int>(b.points.size()), c.segments);
    for (int i = 0; i < c.segments; ++i) {
      const std::size_t si = static_cast<std::size_t>(i);
      // D^k_i lies on the first interpolant, which is near the surface; the domain point maps there.
      EXPECT_LE((s.evaluate(b.domain_points[si].x(), b.domain_points[si].y()) - b.points[si]).norm(), 0.02);
      EXPECT_LE((b.points[(si + 1) % b.points.size()] - b.points[si]).norm(), 0.5 * eps);
      EXPECT_LE((b.curve.evaluate(i) - b.points[si]).norm(), 1e-12);
    }
  }
  // Both curves turn the same way about the centroid line: corresponding points stay on one side.
  const Vec3 axis = c.base[1].centroid - c.base[0].centroid;
  for (int i = 0; i < c.segments; ++i) {
    const Vec3 r0 = c.base[0].points[static_cast<std::size_t>(i)] - c.base[0].centroid;
    const Vec3 r1 = c.base[1].points[static_cast<std::size_t>(i)] - c.base[1].centroid;
    EXPECT_GT((r0 - r0.dot(axis) / axis.squaredNorm() * axis).dot(r1 - r1.dot(axis) / axis.squaredNorm() * axis), 0.0) << i;
  }
  // Halving eps doubles the points, about.
  const ConnectionCurves finer = connection_curves(lower(), upper(), {.eps = eps / 2});
  EXPECT_GE(finer.segments, 2 * c.segments - 4);
}

TEST(BaseDeformation, TheDeformedSurfaceHoldsTheConnectionCurve) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.2});
  for (int k = 0; k < 2; ++k) {
    const CurveOnBase& b = c.base[static_cast<std::size_t>(k)];
    const NurbsSurface s = k == 0 ? lower().surface : upper().surface;
    const DeformedBase d = deform_to_contain(s, b.curve, b.domain_curve, {});
    EXPECT_LE(d.gap, 1e-7) << "face " << k << " after " << d.refinements << " refinements";
    EXPECT_LE(d.displacement, 0.05) << "face " << k;
    EXPECT_GT(d.displacement, 0.0) << "face " << k;
  }
}

// A plane parametrised by length (a planar face as STEP files have it: control points at the
// knots' Greville abscissae, S(u, v) = (u, v, 0)) maps the domain curve to the connection curve
// itself: both interpolate the same points on the same knots. The face is left as it is (not
// refined, not solved for), whatever the other face needs.
TEST(BaseDeformation, AFaceThatHoldsItsCurveIsLeftAsItIs) {
  const std::vector<double> knots{-2, -2, -2, -2, -1, 0, 1, 2, 2, 2, 2};
  std::vector<Vec3> points;
  const double greville[7] = {-2, -5.0 / 3, -1, 0, 1, 5.0 / 3, 2};
  for (double x : greville) {
    for (double y : greville) points.emplace_back(x, y, 0.0);
  }
  BaseFace flat = lower();
  flat.surface = NurbsSurface(3, 3, knots, knots, 7, 7, points);
  const ConnectionCurves c = connection_curves(flat, upper(), {.eps = 0.2});
  const DeformedBase d = deform_to_contain(flat.surface, c.base[0].curve, c.base[0].domain_curve, {});
  EXPECT_LE(d.gap, 1e-12);
  EXPECT_EQ(d.refinements, 0);
  EXPECT_EQ(d.surface.count_u(), flat.surface.count_u());
  EXPECT_EQ(d.surface.count_v(), flat.surface.count_v());
  EXPECT_EQ(d.displacement, 0.0);
  const DeformedBase bent = deform_to_contain(upper().surface, c.base[1].curve, c.base[1].domain_curve, {});
  EXPECT_GT(bent.surface.count_u(), upper().surface.count_u());  // the other face is refined and moved
  EXPECT_GT(bent.displacement, 0.0);
}

// The face's other trims (here a frame around the hole) stay exactly where they were, the
// deformation confined to the rest; without them held the whole face moves.
TEST(BaseDeformation, HeldTrimsStayWhereTheyWere) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.2});
  const CurveOnBase& b = c.base[0];
  const std::vector<Vec2> frame{{-1.9, -1.9}, {1.9, -1.9}, {1.9, 1.9}, {-1.9, 1.9}, {-1.9, -1.9}};
  DeformationOptions o;
  o.held = {closed_polygon(std::span(frame).first(4))};
  const DeformedBase free = deform_to_contain(lower().surface, b.curve, b.domain_curve, {});
  const DeformedBase held = deform_to_contain(lower().surface, b.curve, b.domain_curve, o);
  EXPECT_LE(held.gap, 1e-7);
  EXPECT_GT(held.displacement, 1e-6);
  EXPECT_LE(held.held_displacement, 1e-12);
  EXPECT_EQ(free.held_displacement, 0.0);  // nothing held, nothing measured
  // Measured by hand along the frame: the free deformation moved it.
  double moved_free = 0.0, moved_held = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const Vec2 uv = frame[static_cast<std::size_t>(k / 100)] + (frame[static_cast<std::size_t>(k / 100 + (k < 400))] -
                                                                frame[static_cast<std::size_t>(k / 100)]) * ((k % 100) / 100.0);
    const Vec3 at = lower().surface.evaluate(uv.x(), uv.y());
    moved_free = std::max(moved_free, (free.surface.evaluate(uv.x(), uv.y()) - at).norm());
    moved_held = std::max(moved_held, (held.surface.evaluate(uv.x(), uv.y()) - at).norm());
  }
  EXPECT_GT(moved_free, 1e-5);
  EXPECT_LE(moved_held, 1e-12);
}

// The deformation solves in blocks of the net's shorter rows, renumbering the unknowns when
// those run in u: swapping the surface's u and v (and the curve's domain coordinates) must give
// the same deformed surface, swapped.
TEST(BaseDeformation, SwappingUAndVGivesTheSameSurfaceSwapped) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.2});
  const CurveOnBase& b = c.base[0];
  std::vector<Vec2> swapped_points = b.domain_curve.control_points();
  for (Vec2& p : swapped_points) p = Vec2(p.y(), p.x());
  const geom::NurbsCurve2 swapped_domain(b.domain_curve.degree(), b.domain_curve.knots(), swapped_points,
                                         b.domain_curve.weights());
  const DeformedBase d = deform_to_contain(lower().surface, b.curve, b.domain_curve, {});
  const DeformedBase e = deform_to_contain(geom::swapped_uv(lower().surface), b.curve, swapped_domain, {});
  ASSERT_GT(d.refinements, 0);
  ASSERT_NE(d.surface.count_u(), d.surface.count_v());  // one of the two runs renumbers
  ASSERT_EQ(d.surface.count_u(), e.surface.count_v());
  ASSERT_EQ(d.surface.count_v(), e.surface.count_u());
  double off = 0.0;
  for (int i = 0; i < d.surface.count_u(); ++i) {
    for (int j = 0; j < d.surface.count_v(); ++j) off = std::max(off, (d.surface.control_point(i, j) - e.surface.control_point(j, i)).norm());
  }
  EXPECT_LE(off, 1e-8);  // rounding: the curve's conditions outweigh the energy a thousandfold
  EXPECT_LE(e.gap, 1e-7);
}

// A rational half cylinder, two quarter arcs whose knot between them is twofold: deformed to
// hold a wavy loop around that knot, it must stay as smooth across it as it was (C1), the
// control points there following their neighbours.
// A surface of degree 2 in u with a knot of full multiplicity at u = 1, whose net is tangent-
// continuous across it: deformed to hold a loop that crosses the knot, it must stay smooth there
// (the control points at the knot follow their neighbours, knot_continuity_map), also with u and v
// swapped. Rational: a half cylinder of quarter arcs; else the same net unweighted.
void expect_smooth_across_the_full_knot(bool rational) {
  const double w = rational ? std::sqrt(0.5) : 1.0;
  const std::vector<double> ku{0, 0, 0, 1, 1, 2, 2, 2}, kv{0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  const Vec2 arc[5] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};
  const double arc_weight[5] = {1, w, 1, w, 1};
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 6; ++j) {
      points.emplace_back(arc[i].x(), arc[i].y(), 3.0 * j / 5);
      weights.push_back(arc_weight[i]);
    }
  }
  const NurbsSurface s(2, 3, ku, kv, 5, 6, points, rational ? weights : std::vector<double>{});
  ASSERT_EQ(s.is_rational(), rational);
  // A loop about (1, 1.5) in the domain, its 3D curve waving off the surface along the normal.
  const int n = 24;
  Eigen::MatrixXd values(n, 5);
  std::vector<double> params;
  for (int k = 0; k <= n; ++k) params.push_back(k);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    const Vec2 uv(1 + 0.5 * std::cos(a), 1.5 + 0.8 * std::sin(a));
    const Vec3 p = s.evaluate(uv.x(), uv.y()) + 0.01 * std::cos(3 * a) * s.normal(uv.x(), uv.y());
    values.row(k) << p.x(), p.y(), p.z(), uv.x(), uv.y();
  }
  const geom::InterpolatedColumns c = geom::interpolate_cubic_columns(values, true, params);
  const geom::NurbsCurve3 curve = geom::curve_of_columns<3>(c, 0);
  const geom::NurbsCurve2 domain = geom::curve_of_columns<2>(c, 3);
  // The same with u and v swapped: the twofold knot in v.
  std::vector<Vec2> swapped_points = domain.control_points();
  for (Vec2& p : swapped_points) p = Vec2(p.y(), p.x());
  const geom::NurbsCurve2 swapped_domain(domain.degree(), domain.knots(), swapped_points, domain.weights());
  for (bool swapped : {false, true}) {
    const DeformedBase d = swapped ? deform_to_contain(geom::swapped_uv(s), curve, swapped_domain, {})
                                   : deform_to_contain(s, curve, domain, {});
    EXPECT_LE(d.gap, 1e-7);
    EXPECT_GT(d.displacement, 0.005);
    // The derivatives on either side of the knot (u = 1), by differences: equal within their error.
    auto at = [&](double u, double v) { return swapped ? d.surface.evaluate(v, u) : d.surface.evaluate(u, v); };
    const double h = 1e-7;
    double jump = 0.0;
    for (int k = 0; k <= 30; ++k) {
      const double v = 3.0 * k / 30;
      const Vec3 left = (at(1.0, v) - at(1.0 - h, v)) / h, right = (at(1.0 + h, v) - at(1.0, v)) / h;
      jump = std::max(jump, (right - left).norm() / right.norm());
    }
    EXPECT_LE(jump, 1e-5) << (swapped ? "knot in v" : "knot in u") << (rational ? ", rational" : ", polynomial");
  }
}

TEST(BaseDeformation, ACylindersQuarterKnotStaysSmooth) { expect_smooth_across_the_full_knot(true); }

// The polynomial surface's energy matrix is filled only in the columns the solve reads: through
// the knot's map too.
TEST(BaseDeformation, APolynomialFullKnotStaysSmooth) { expect_smooth_across_the_full_knot(false); }

TEST(BlockBandCholesky, SolvesLikeADenseCholeskyAndRefusesAnIndefiniteMatrix) {
  // Block rows of 5, coupled two block rows apart: a random band B^T B plus the identity.
  const int block = 5, rows = 9, n = block * rows, width = 2;
  std::srand(7);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (std::abs(i / block - j / block) <= width && j <= i) dense(i, j) = dense(j, i) = Eigen::internal::random<double>(-1, 1);
    }
  }
  // Diagonally dominant: positive definite.
  for (int i = 0; i < n; ++i) dense(i, i) = dense.row(i).cwiseAbs().sum() + 1.0;
  const Eigen::SparseMatrix<double> sparse = dense.sparseView();
  const std::vector<int> rows_of_5(static_cast<std::size_t>(rows), block);
  const BlockBandCholesky factor(sparse, rows_of_5);
  ASSERT_TRUE(factor.ok());
  EXPECT_EQ(factor.bandwidth(), width);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  const Eigen::MatrixXd x = factor.solve(b);
  EXPECT_LE((x - dense.llt().solve(b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((dense * x - b).cwiseAbs().maxCoeff(), 1e-12);
  dense(n - 1, n - 1) = -1.0;
  const BlockBandCholesky indefinite(Eigen::SparseMatrix<double>(dense.sparseView()), rows_of_5);
  EXPECT_FALSE(indefinite.ok());
  EXPECT_THROW(indefinite.solve(b), Error);
  EXPECT_THROW(BlockBandCholesky(sparse, std::vector<int>(11, 4)), Error);  // 44 unknowns for a matrix of 45
}

// A ring's energy where every blend is alike: the same block row after row (block tridiagonal
// Toeplitz, a different last row), given block by block. The factor's rows converge; once they
// repeat, the rest are copied, and the solve is still the dense Cholesky's. With the
// comparison off (tolerance 0) nothing is copied; a last row that differs is computed.
TEST(BlockBandCholesky, RepeatingRowsAreCopiedOnceTheFactorSettlesAndSolveAlike) {
  const int block = 4, rows = 60, n = block * rows;
  std::srand(5);
  const Eigen::MatrixXd coupling = Eigen::MatrixXd::Random(block, block);
  Eigen::MatrixXd diagonal = Eigen::MatrixXd::Random(block, block);
  diagonal = (diagonal * diagonal.transpose()).eval();
  diagonal.diagonal().array() += 2.0 * block + 1.0;  // dominant over the two couplings either side
  Eigen::MatrixXd last = diagonal;
  last(0, 0) += 3.0;
  auto fill = [&](int i, int j, Eigen::Ref<Eigen::MatrixXd> b) { b = i == j ? (i == rows - 1 ? last : diagonal) : coupling; };
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < rows; ++i) {
    dense.block(i * block, i * block, block, block) = i == rows - 1 ? last : diagonal;
    if (i > 0) {
      dense.block(i * block, (i - 1) * block, block, block) = coupling;
      dense.block((i - 1) * block, i * block, block, block) = coupling.transpose();
    }
  }
  const std::vector<int> sizes(static_cast<std::size_t>(rows), block);
  const BlockBandCholesky copying(sizes, 1, fill);
  const BlockBandCholesky computing(sizes, 1, fill, 0.0);
  ASSERT_TRUE(copying.ok());
  ASSERT_TRUE(computing.ok());
  EXPECT_GT(copying.copied_rows(), rows / 2);
  EXPECT_LT(copying.copied_rows(), rows - 2);  // the first rows and the last are computed
  EXPECT_EQ(computing.copied_rows(), 0);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  const Eigen::MatrixXd expected = dense.llt().solve(b);
  EXPECT_LE((copying.solve(b) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((computing.solve(b) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(BlockBandCholesky(std::vector<int>{4, 0, 4}, 1, fill), Error);  // no empty rows given block by block

  // Two blocks wide, and a row in the middle that differs: two runs, each copied only once two
  // consecutive rows (the band's width) have settled.
  const Eigen::MatrixXd far = 0.3 * Eigen::MatrixXd::Random(block, block);
  Eigen::MatrixXd odd = diagonal;
  odd(1, 1) += 2.0;
  const int breaks = rows / 2;
  auto wide = [&](int i, int j, Eigen::Ref<Eigen::MatrixXd> out) {
    out = i == j ? (i == breaks ? odd : diagonal) : (i - j == 1 ? coupling : far);
  };
  Eigen::MatrixXd wide_dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < rows; ++i) {
    for (int j = std::max(0, i - 2); j <= i; ++j) {
      Eigen::MatrixXd entry(block, block);
      wide(i, j, entry);
      wide_dense.block(i * block, j * block, block, block) = entry;
      if (j < i) wide_dense.block(j * block, i * block, block, block) = entry.transpose();
    }
  }
  const BlockBandCholesky two_runs(sizes, 2, wide);
  ASSERT_TRUE(two_runs.ok());
  EXPECT_GT(two_runs.copied_rows(), rows / 2);
  EXPECT_LT(two_runs.copied_rows(), rows - 6);  // each run's first rows, and the odd row's neighbourhood
  EXPECT_LE((two_runs.solve(b) - wide_dense.llt().solve(b)).cwiseAbs().maxCoeff(), 1e-12);
}

// A closed ring of 5 x 5 blocks, each row coupled with both neighbours (the last with the
// first): the arrow factorisation solves as the dense Cholesky does, on rings as short as 3,
// and refuses an indefinite ring and a ring too short.
TEST(RingBlockCholesky, SolvesAClosedRingLikeADenseCholeskyAndRefusesAnIndefiniteOne) {
  using Ring = RingBlockCholesky<5>;
  std::srand(13);
  for (int n : {3, 4, 7, 40}) {
    std::vector<Ring::Block> diagonal(static_cast<std::size_t>(n)), coupling(static_cast<std::size_t>(n));
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(5 * n, 5 * n);
    for (int m = 0; m < n; ++m) {
      const Ring::Block r = Ring::Block::Random();
      diagonal[static_cast<std::size_t>(m)] = r * r.transpose() + 12.0 * Ring::Block::Identity();
      coupling[static_cast<std::size_t>(m)] = Ring::Block::Random();
    }
    for (int m = 0; m < n; ++m) {
      const int next = (m + 1) % n;
      dense.block<5, 5>(5 * m, 5 * m) = diagonal[static_cast<std::size_t>(m)];
      dense.block<5, 5>(5 * next, 5 * m) = coupling[static_cast<std::size_t>(m)];
      dense.block<5, 5>(5 * m, 5 * next) = coupling[static_cast<std::size_t>(m)].transpose();
    }
    const Ring ring(diagonal, coupling);
    ASSERT_TRUE(ring.ok()) << n;
    const Eigen::VectorXd b = Eigen::VectorXd::Random(5 * n);
    EXPECT_LE((ring.solve(b) - dense.llt().solve(b)).cwiseAbs().maxCoeff(), 1e-12) << n;
    diagonal.back()(2, 2) = -50.0;
    const Ring indefinite(diagonal, coupling);
    EXPECT_FALSE(indefinite.ok()) << n;
    EXPECT_THROW(indefinite.solve(b), Error);
  }
  EXPECT_THROW(Ring(std::vector<Ring::Block>(2, Ring::Block::Identity()), std::vector<Ring::Block>(2, Ring::Block::Zero())), Error);
}

// Both tasks fail: the first one's error is reported every time, whichever thread failed
// first (the second fails at once, the first after a while); one failing is reported alone.
TEST(ParallelTasks, TheFirstTasksErrorIsReportedWhenSeveralFail) {
  for (int round = 0; round < 20; ++round) {
    try {
      run_in_parallel(
          [] {
            volatile double spin = 0.0;
            for (int i = 0; i < 200000; ++i) spin = spin + 1.0;
            throw Error(ErrorCode::kInvalidArgument, "first");
          },
          [] { throw Error(ErrorCode::kSingular, "second"); });
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find("first"), 0u) << e.what();
    }
  }
  int ran = 0;
  EXPECT_THROW(run_in_parallel([&] { ++ran; }, [] { throw Error(ErrorCode::kSingular, "second"); }, [] {}), Error);
  EXPECT_EQ(ran, 1);
}

TEST(BlockBandCholesky, RowsOfDifferentSizesAndEmptyOnesSolveLikeADenseCholesky) {
  // A deformation confined near a curve keeps a different number of each net row's control
  // points, none of some rows: blocks of those sizes, coupled two rows apart.
  const std::vector<int> sizes{3, 0, 5, 2, 0, 0, 4, 1, 6};
  std::vector<int> row_of;
  for (std::size_t r = 0; r < sizes.size(); ++r) row_of.insert(row_of.end(), static_cast<std::size_t>(sizes[r]), static_cast<int>(r));
  const int n = static_cast<int>(row_of.size()), width = 2;
  std::srand(11);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (row_of[static_cast<std::size_t>(i)] - row_of[static_cast<std::size_t>(j)] <= width) {
        dense(i, j) = dense(j, i) = Eigen::internal::random<double>(-1, 1);
      }
    }
  }
  for (int i = 0; i < n; ++i) dense(i, i) = dense.row(i).cwiseAbs().sum() + 1.0;
  const BlockBandCholesky factor(Eigen::SparseMatrix<double>(dense.sparseView()), sizes);
  ASSERT_TRUE(factor.ok());
  // Rows 1, 4 and 5 are empty: two rows apart in the net are at most two apart without them.
  EXPECT_EQ(factor.bandwidth(), width);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  EXPECT_LE((factor.solve(b) - dense.llt().solve(b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(BlockBandCholesky(Eigen::SparseMatrix<double>(dense.sparseView()), std::vector<int>{3, 5}), Error);
  EXPECT_THROW(factor.solve(Eigen::MatrixXd::Zero(n - 1, 1)), Error);
}

TEST(CuthillMcKee, TurnsShuffledRingsIntoNarrowBandsAndFactorsLikeADenseCholesky) {
  // Two rings (the blends' closed systems), each unknown coupled to the three on either side,
  // numbered at random: the numbering's band is as wide as the matrix, the ordering's at most
  // three times a ring's half width (breadth-first search numbers a ring from both sides).
  const int ring = 40, half = 3, n = 2 * ring;
  std::vector<int> shuffled(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) shuffled[static_cast<std::size_t>(i)] = i;
  std::mt19937 random(5);
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < 2; ++r) {
    for (int i = 0; i < ring; ++i) {
      for (int d = 1; d <= half; ++d) {
        const int a = shuffled[static_cast<std::size_t>(r * ring + i)];
        const int b = shuffled[static_cast<std::size_t>(r * ring + (i + d) % ring)];
        dense(a, b) = dense(b, a) = Eigen::internal::random<double>(-1, 1);
      }
    }
  }
  for (int i = 0; i < n; ++i) dense(i, i) = dense.row(i).cwiseAbs().sum() + 1.0;
  const Eigen::SparseMatrix<double> sparse = dense.sparseView();
  auto bandwidth = [&](const Eigen::MatrixXd& m) {
    int w = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (m(i, j) != 0.0) w = std::max(w, std::abs(i - j));
      }
    }
    return w;
  };
  const auto p = reverse_cuthill_mckee(sparse);
  std::vector<int> seen(p.indices().data(), p.indices().data() + n);
  std::sort(seen.begin(), seen.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(seen[static_cast<std::size_t>(i)], i);  // a permutation
  // Row i of the ordered matrix is unknown p[i].
  Eigen::MatrixXd ordered(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) ordered(i, j) = dense(p.indices()[i], p.indices()[j]);
  }
  EXPECT_GT(bandwidth(dense), n / 2);
  EXPECT_LE(bandwidth(ordered), 3 * half);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, CuthillMcKeeOrdering> factor(sparse);
  ASSERT_EQ(factor.info(), Eigen::Success);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
  EXPECT_LE((Eigen::MatrixXd(factor.solve(b)) - dense.llt().solve(b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(reverse_cuthill_mckee(Eigen::SparseMatrix<double>(3, 4)), Error);
}

TEST(CurveFitToFace, TheTruedCurveHoldsItsFaceAndLiesInItsTangentPlaneAtTheG1Points) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.2});
  for (int k = 0; k < 2; ++k) {
    const CurveOnBase& b = c.base[static_cast<std::size_t>(k)];
    const NurbsSurface s = deform_to_contain(k == 0 ? lower().surface : upper().surface, b.curve, b.domain_curve, {}).surface;
    const FittedCurve fit = curve_fit_to_face(b, s, c.segments);
    const geom::NurbsCurve3& fitted = fit.curve;
    ASSERT_EQ(fitted.size(), 3 * kBlendsPerSegment * c.segments + 1);
    // Off the tangent plane: the deformed curve by about 1e-5 rad, the trued one by rounding.
    auto off_plane = [&](const geom::NurbsCurve3& curve, double t) {
      const Vec2 uv = b.domain_curve.evaluate(t);
      const Vec3 d = curve.derivative(t, 1);
      return std::abs(s.normal(uv.x(), uv.y()).normalized().dot(d.normalized()));
    };
    double deformed = 0.0, trued = 0.0, gap = 0.0;
    for (double t : g1_constraint_parameters(c.segments)) {
      deformed = std::max(deformed, off_plane(b.curve, t));
      trued = std::max(trued, off_plane(fitted, t));
    }
    // At the fitted points (where the connection's G0 is measured) and at as many between them.
    double between = 0.0;
    const int per_segment = 2 * kSamplesPerBlend * kBlendsPerSegment;
    for (int j = 0; j <= per_segment * c.segments; ++j) {
      const double t = static_cast<double>(j) / per_segment;
      const Vec2 uv = b.domain_curve.evaluate(t);
      double& g = j % 2 == 0 ? gap : between;
      g = std::max(g, (fitted.evaluate(t) - s.evaluate(uv.x(), uv.y())).norm());
    }
    EXPECT_LE(between, 1e-7) << "face " << k;
    EXPECT_GT(deformed, 1e-7) << "face " << k;
    EXPECT_LE(trued, 1e-12) << "face " << k;
    EXPECT_LE(gap, 1e-7) << "face " << k;
    EXPECT_NEAR(fit.gap, gap, 1e-12) << "face " << k;  // its own figure
    // C1 with equal spans at every joint: the blends built on it can meet C1 along it.
    for (int j = 1; j < kBlendsPerSegment * c.segments; ++j) {
      const Vec3 in = fitted.control_point(3 * j) - fitted.control_point(3 * j - 1);
      const Vec3 out = fitted.control_point(3 * j + 1) - fitted.control_point(3 * j);
      EXPECT_LE((in - out).norm(), 1e-12) << "joint " << j;
    }
  }
}

// The fit and the derivatives at the thirds sample each segment [i, i + 1] of the domain curve
// alike; a curve whose pieces are not those segments is refused, naming what it has.
TEST(CurveFitToFace, RefusesADomainCurveWhosePiecesAreNotTheSegments) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.4});
  CurveOnBase b = c.base[0];
  std::vector<double> knots = b.domain_curve.knots();
  for (double& t : knots) t *= 0.5;  // pieces [i/2, (i + 1)/2]
  b.domain_curve = geom::NurbsCurve2(b.domain_curve.degree(), knots, b.domain_curve.control_points());
  try {
    (void)curve_fit_to_face(b, lower().surface, c.segments);
    ADD_FAILURE() << "a domain curve on half spans was fitted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("are not the"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)derivatives_at_thirds(lower().surface, b, c.segments), Error);
}

TEST(ConnectionCurves, BadPolygonsAreRefused) {
  auto refused = [](BaseFace a, const std::string& words) {
    try {
      connection_curves(a, upper(), {.eps = 0.2});
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  BaseFace open = lower();
  open.polygon.pop_back();
  refused(open, "face 0: the trimming polygon is not closed");
  BaseFace bowtie = lower();
  bowtie.polygon = {{-0.5, -0.5}, {0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}};
  refused(bowtie, "crosses itself");
  // A circle of 64 sides whose vertex 20 is pulled across the hole to beyond vertex 52: sides
  // 19 and 20 (into and out of it) cross the far side there, and the first pair in order is
  // named, (19, 52), as checking every pair finds it (session 28's code said the same).
  BaseFace pulled = lower();
  pulled.polygon = lake(Vec2(0, 0), 0.8, 64);
  const Vec2 far_side = pulled.polygon[52];
  pulled.polygon[20] = 1.1 * far_side;
  refused(pulled, "crosses itself (sides 19 and 52)");
  BaseFace outside = lower();
  outside.polygon = lake(Vec2(1.5, 0), 1.0, 12);
  refused(outside, "outside the surface's domain");
  EXPECT_THROW(connection_curves(lower(), upper(), {.eps = 0.0}), Error);
  // An eps that asks for more aligned points than allowed stops the subdivision, saying so.
  try {
    (void)connection_curves(lower(), upper(), {.eps = 1e-3, .max_points = 64});
    ADD_FAILURE() << "eps 1e-3 aligned within 64 points";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs more than 64 points"), std::string::npos) << e.what();
  }
  // The limit holds for the whole loop, not only for each half of it (they are aligned apart).
  const int aligned = connection_curves(lower(), upper(), {.eps = 0.2}).segments;
  EXPECT_NO_THROW((void)connection_curves(lower(), upper(), {.eps = 0.2, .max_points = aligned}));
  EXPECT_THROW((void)connection_curves(lower(), upper(), {.eps = 0.2, .max_points = aligned - 1}), Error);
  EXPECT_THROW(connection_curves(lower(), lower(), {.eps = 0.2}), Error);  // the centroids coincide
}

TEST(ThinPlate, TranslationsAndLinearDisplacementsHaveTheirClosedFormEnergy) {
  const NurbsSurface s = sheet(0.0, 0.3, 0.0);  // domain [-2, 2]^2
  const EnergyWeights w{.bending = 1.0, .stretching = 0.1, .spring = 0.01};
  const Eigen::SparseMatrix<double> a = thin_plate_matrix(s, w);
  const int n = s.count_u() * s.count_v();
  // V = (1, 2, 3) everywhere: only the spring term, 1/2 gamma |t|^2 x area.
  Eigen::MatrixXd t(n, 3);
  t.rowwise() = Eigen::RowVector3d(1, 2, 3);
  EXPECT_NEAR(thin_plate_energy(a, t), 0.5 * 0.01 * 14.0 * 16.0, 1e-12);
  // V = u along z (control values at the Greville abscissae reproduce it): stretching 1 and
  // spring u^2: 1/2 (beta x 16 + gamma x 64 / 3).
  Eigen::MatrixXd lin = Eigen::MatrixXd::Zero(n, 3);
  for (int i = 0; i < s.count_u(); ++i) {
    const double greville = (s.knots_u()[static_cast<std::size_t>(i + 1)] + s.knots_u()[static_cast<std::size_t>(i + 2)] +
                             s.knots_u()[static_cast<std::size_t>(i + 3)]) / 3;
    for (int j = 0; j < s.count_v(); ++j) lin(i * s.count_v() + j, 2) = greville;
  }
  EXPECT_NEAR(thin_plate_energy(a, lin), 0.5 * (0.1 * 16.0 + 0.01 * 64.0 / 3.0), 1e-12);
  EXPECT_THROW(thin_plate_matrix(s, {.bending = -1.0}), Error);
  // The polynomial surface's tensor-product assembly against the quadrature a rational surface
  // gets: the same sheet with every weight 2 is the same surface.
  std::vector<Vec3> points;
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) points.push_back(s.control_point(i, j));
  }
  const NurbsSurface rational(3, 3, s.knots_u(), s.knots_v(), s.count_u(), s.count_v(), points,
                              std::vector<double>(points.size(), 2.0));
  ASSERT_TRUE(rational.is_rational());
  EXPECT_LE((Eigen::MatrixXd(thin_plate_matrix(rational, w)) - Eigen::MatrixXd(a)).cwiseAbs().maxCoeff(), 1e-12);
  // Only some columns asked for (a deformation's free control points): those are the whole
  // matrix's, the others empty.
  std::vector<char> columns(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; k += 3) columns[static_cast<std::size_t>(k)] = 1;
  const Eigen::MatrixXd some(thin_plate_matrix(s, w, &columns)), whole(a);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd expected = columns[static_cast<std::size_t>(k)] ? Eigen::VectorXd(whole.col(k)) : Eigen::VectorXd::Zero(n);
    const double off = (some.col(k) - expected).cwiseAbs().maxCoeff();
    ASSERT_EQ(off, 0.0) << "column " << k;
  }
  columns.pop_back();
  EXPECT_THROW(thin_plate_matrix(s, w, &columns), Error);
}

TEST(ConstrainedMinimum, ImpliedConstraintsAreDroppedAndInconsistentOnesNamed) {
  // Three unknowns, energy |x - x0|^2 / 2; x0 + x1 = 2 stated twice and x2 = 5.
  Eigen::SparseMatrix<double> a(3, 3);
  a.setIdentity();
  const Eigen::MatrixXd x0 = Eigen::MatrixXd::Zero(3, 1);
  Eigen::SparseMatrix<double> b(3, 3);
  b.insert(0, 0) = 1;
  b.insert(0, 1) = 1;
  b.insert(1, 0) = 2;
  b.insert(1, 1) = 2;
  b.insert(2, 2) = 1;
  Eigen::MatrixXd rhs(3, 1);
  rhs << 2, 4, 5;
  const ConstrainedSolution s = constrained_minimum(a, x0, b, rhs, {}, [](int r) { return std::to_string(r); });
  EXPECT_EQ(s.dropped, 1);
  EXPECT_NEAR(s.x(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.x(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.x(2, 0), 5.0, 1e-12);
  rhs(1, 0) = 5;  // now 2 x0 + 2 x1 = 5 contradicts x0 + x1 = 2
  try {
    constrained_minimum(a, x0, b, rhs, {}, [](int r) { return "constraint " + std::to_string(r); });
    ADD_FAILURE() << "inconsistent constraints accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistent: constraint"), std::string::npos) << e.what();
  }
}

// Constraints that fix unknowns or have one of their own to be solved for are eliminated (the
// null-space method); the minimum must be the KKT system's, solved densely here.
TEST(ConstrainedMinimum, EliminatedConstraintsGiveTheKktMinimum) {
  const int n = 12;
  std::srand(11);
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd a = m.transpose() * m + Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd f = Eigen::MatrixXd::Random(n, 2);
  // x3 fixed; x0 + 2 x1 - x3 (solved for x1, the larger of its own), 3 x4 + x5 + 4 x6 (for x6),
  // x7 - x8 (either).
  Eigen::MatrixXd bd = Eigen::MatrixXd::Zero(4, n);
  bd(0, 3) = 2.0;
  bd(1, 0) = 1.0, bd(1, 1) = 2.0, bd(1, 3) = -1.0;
  bd(2, 4) = 3.0, bd(2, 5) = 1.0, bd(2, 6) = 4.0;
  bd(3, 7) = 1.0, bd(3, 8) = -1.0;
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(4, 2);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + 4, n + 4);
  kkt.topLeftCorner(n, n) = a;
  kkt.topRightCorner(n, 4) = bd.transpose();
  kkt.bottomLeftCorner(4, n) = bd;
  Eigen::MatrixXd full_rhs(n + 4, 2);
  full_rhs << f, rhs;
  const Eigen::MatrixXd expected = kkt.fullPivLu().solve(full_rhs).topRows(n);
  const ConstrainedSolution s = constrained_quadratic_minimum(Eigen::SparseMatrix<double>(a.sparseView()), f,
                                                              Eigen::SparseMatrix<double>(bd.sparseView()), rhs, {},
                                                              [](int r) { return std::to_string(r); });
  EXPECT_EQ(s.dropped, 0);
  EXPECT_LE((s.x - expected).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LE(s.residual, 1e-12);
  // Prepared once, solved for other right-hand sides: each the KKT system's minimum.
  const PreparedMinimum prepared(Eigen::SparseMatrix<double>(a.sparseView()), Eigen::SparseMatrix<double>(bd.sparseView()), {});
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::MatrixXd f2 = Eigen::MatrixXd::Random(n, 3), rhs2 = Eigen::MatrixXd::Random(4, 3);
    Eigen::MatrixXd full2(n + 4, 3);
    full2 << f2, rhs2;
    const ConstrainedSolution again = prepared.solve(f2, rhs2, [](int r) { return std::to_string(r); });
    EXPECT_LE((again.x - kkt.fullPivLu().solve(full2).topRows(n)).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
  }
  EXPECT_THROW(prepared.solve(f, Eigen::MatrixXd::Zero(3, 2), [](int r) { return std::to_string(r); }), Error);
  // x3 fixed twice, inconsistently: the KKT path (no unknown of their own) names the conflict.
  Eigen::MatrixXd twice = Eigen::MatrixXd::Zero(2, n);
  twice(0, 3) = 1.0;
  twice(1, 3) = 1.0;
  Eigen::MatrixXd values(2, 2);
  values << 1, 1, 2, 2;
  try {
    constrained_quadratic_minimum(Eigen::SparseMatrix<double>(a.sparseView()), f,
                                  Eigen::SparseMatrix<double>(twice.sparseView()), values, {},
                                  [](int r) { return "constraint " + std::to_string(r); });
    ADD_FAILURE() << "x3 = 1 and x3 = 2 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistent: constraint"), std::string::npos) << e.what();
  }
}

// The size of the fixture: the diagonal of the box of both polygons' images.
double model_size() {
  geom::Box3 box;
  for (const BaseFace& f : {lower(), upper()}) {
    for (const Vec2& v : f.polygon) box.extend(f.surface.evaluate(v.x(), v.y()));
  }
  return box.extent().norm();
}

TEST(Connection, MeetsBothFacesG1AndIsC1Inside) {
  const Connection c = connect_faces(lower(), upper());
  const ConnectionQuality& q = c.quality;
  EXPECT_LE(q.g0_max, 1e-7 * model_size());
  EXPECT_LE(q.g0_rms, q.g0_max);
  EXPECT_LE(q.g1_constraint_degrees, 1e-6);  // the curves trued up to the deformed faces there
  EXPECT_LE(q.g1_max_degrees, 0.5);
  EXPECT_LE(q.interior_c1, 1e-9);
  EXPECT_LE(q.interior_g1_degrees, 1e-4);
  // Each curve fitted to its face as given lies on it within the tolerance: the faces are left
  // as they were.
  for (std::size_t k = 0; k < 2; ++k) {
    const DeformedBase& b = c.bases[k];
    EXPECT_FALSE(b.deformed) << "face " << k;
    EXPECT_EQ(b.displacement, 0.0) << "face " << k;
    EXPECT_EQ(b.surface.homogeneous_points(), (k == 0 ? lower() : upper()).surface.homogeneous_points()) << "face " << k;
  }
  EXPECT_GT(c.unknowns, c.constraints);
  EXPECT_TRUE(c.warning.empty()) << c.warning;
  // The composite surface is the blends: it runs from face 0's curve to face 1's.
  EXPECT_LE((c.surface.evaluate(0.0, 0.0) - c.curves.base[0].curve.evaluate(0.0)).norm(), 1e-12);
  EXPECT_LE((c.surface.evaluate(0.0, 1.0) - c.curves.base[1].curve.evaluate(0.0)).norm(), 1e-12);
  // Smoother than Filip's Hermite blending on the same curves, which is not even C1 inside.
  ConnectOptions hermite;
  hermite.method = BlendMethod::kHermite;
  const Connection h = connect_faces(lower(), upper(), hermite);
  EXPECT_LT(q.energy, h.quality.energy);
  EXPECT_GT(h.quality.interior_c1, 1e-8);
  // The measure itself, again, with the same figures; refused for a net of other curves' blends
  // and for no samples.
  const std::array<NurbsSurface, 2> bases{c.bases[0].surface, c.bases[1].surface};
  const ConnectionQuality again = measure_connection(c.net, c.curves, bases, ConnectOptions{}.weights);
  EXPECT_EQ(again.g0_max, q.g0_max);
  EXPECT_EQ(again.g1_max_degrees, q.g1_max_degrees);
  EXPECT_EQ(again.energy, q.energy);
  const BlendNet other(c.net.pieces() + kBlendsPerSegment, c.net.spans_v());
  EXPECT_THROW((void)measure_connection(other, c.curves, bases, ConnectOptions{}.weights), Error);
  EXPECT_THROW((void)measure_connection(c.net, c.curves, bases, ConnectOptions{}.weights, 0), Error);
}

// The seed deforms both faces whatever their curves need (FaceDeformation::kAlways): they then
// move a little and connect as well. By default a face is deformed only where its curve, fitted
// to it as given, misses it by more than the tolerance: at a coarse eps (16 segments), one cubic
// piece per blend cannot follow the more curved lower face closely enough, but can the upper.
TEST(Connection, AFaceIsDeformedOnlyWhereItsFittedCurveMissesIt) {
  const double target = 1e-7 * model_size();
  auto expect_connected = [&](const Connection& c, const std::string& what) {
    EXPECT_LE(c.quality.g0_max, target) << what;
    EXPECT_LE(c.quality.g1_constraint_degrees, 1e-6) << what;
    EXPECT_LE(c.quality.g1_max_degrees, 0.5) << what;
    EXPECT_LE(c.quality.interior_c1, 1e-9) << what;
  };
  ConnectOptions always;
  always.deformation = FaceDeformation::kAlways;
  const Connection both = connect_faces(lower(), upper(), always);
  expect_connected(both, "always");
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(both.bases[k].deformed) << "face " << k;
    EXPECT_GT(both.bases[k].displacement, 0.0) << "face " << k;
    EXPECT_LE(both.bases[k].displacement, 1e-3) << "face " << k;  // the curves were near the faces
  }
  ConnectOptions coarse;
  coarse.eps = 0.7;
  const Connection one = connect_faces(lower(), upper(), coarse);
  expect_connected(one, "at eps 0.7");
  EXPECT_TRUE(one.bases[0].deformed);
  EXPECT_GT(one.bases[0].displacement, 0.0);
  EXPECT_LE(one.bases[0].gap, target);
  EXPECT_FALSE(one.bases[1].deformed);
  EXPECT_EQ(one.bases[1].surface.homogeneous_points(), upper().surface.homogeneous_points());
  // What decided it: the fit on each face as given.
  const ConnectionCurves curves = connection_curves(lower(), upper(), {.eps = 0.7});
  std::array<double, 2> missed{};
  for (std::size_t k = 0; k < 2; ++k) {
    const NurbsSurface& face = (k == 0 ? lower() : upper()).surface;
    missed[k] = curve_fit_to_face(curves.base[k], face, curves.segments).gap;
  }
  EXPECT_GT(missed[0], target);
  EXPECT_LE(missed[1], target);
}

TEST(Connection, G1BetweenConstraintPointsShrinksWithEps) {
  // The seed's own energy (the displacement from the initial blends) leaves the most room
  // between the G1 points.
  ConnectOptions o;
  o.target = EnergyTarget::kDisplacement;
  o.eps = 0.2;
  const double coarse = connect_faces(lower(), upper(), o).quality.g1_max_degrees;
  o.eps = 0.1;
  const double fine = connect_faces(lower(), upper(), o).quality.g1_max_degrees;
  EXPECT_LT(fine, 0.75 * coarse) << coarse << " -> " << fine;
  EXPECT_LE(fine, 0.5);
}

// The optimisation's system does not depend on the geometry: set up once, it gives for every
// tension what a system set up for that call gives, and refuses a net of another size.
TEST(BlendSystem, SetUpOnceItServesEveryTensionOnTheSameSegments) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.2});
  const std::array<NurbsSurface, 2> bases{lower().surface, upper().surface};
  const EnergyWeights w;
  const BlendSystem system(c.segments, 4, w, EnergyTarget::kShape);
  for (const Tension t : {Tension{0.1, 0.1}, Tension{0.5, 1.0}}) {
    const BlendNet initial = initial_blends(c, bases, t, 4);
    const OptimizedBlends once = optimize_blends(initial, c, bases, t, w, EnergyTarget::kShape);
    const OptimizedBlends reused = system.optimize(initial, c, bases, t);
    double off = 0.0;
    for (int col = 0; col < initial.columns(); ++col) {
      for (int row = 0; row < initial.rows(); ++row) off = std::max(off, (once.net.at(col, row) - reused.net.at(col, row)).norm());
    }
    EXPECT_EQ(off, 0.0) << "w " << t.w1 << ", " << t.w2;
    EXPECT_EQ(once.energy, reused.energy);
    // Its constraints, checked here on the net itself: G1 at the first column of every blend
    // (the cross tangent w V / (3 spans)), C1 across every blend boundary.
    const BlendNet& net = reused.net;
    const std::vector<double> g1_at = g1_constraint_parameters(c.segments);
    double g1 = 0.0, c1 = 0.0;
    for (std::size_t k = 0; k < g1_at.size(); ++k) {
      const int col = 3 * static_cast<int>(k);
      for (int side = 0; side < 2; ++side) {
        const int edge = side == 0 ? 0 : net.rows() - 1, inner = side == 0 ? 1 : net.rows() - 2;
        const Vec3 v = outward_derivative(bases[static_cast<std::size_t>(side)], c.base[static_cast<std::size_t>(side)], g1_at[k]);
        const Vec3 expected = net.at(col, edge) + (side == 0 ? t.w1 : t.w2) / 12.0 * v;
        g1 = std::max(g1, (net.at(col, inner) - expected).norm());
      }
      for (int l = 1; l + 1 < net.rows(); ++l) {
        const int before = (col + net.columns() - 1) % net.columns();
        c1 = std::max(c1, (net.at(before, l) + net.at(col + 1, l) - 2.0 * net.at(col, l)).norm());
      }
    }
    EXPECT_LE(g1, 1e-9) << "w " << t.w1 << ", " << t.w2;
    EXPECT_LE(c1, 1e-9) << "w " << t.w1 << ", " << t.w2;
  }
  EXPECT_THROW(system.optimize(initial_blends(c, bases, {}, 3), c, bases, {}), Error);
}

// The system solves its constraints by construction; the general constrained solver
// (constrained_minimum) given the seed's problem as it states it (the net's thin-plate energy of
// the displacement from the start, the G1 and C1 rows) finds the same net. Without the hold on
// the rows next to the curves, which the seed does not have.
TEST(BlendSystem, FindsTheGeneralSolversConstrainedMinimum) {
  const ConnectionCurves c = connection_curves(lower(), upper(), {.eps = 0.5});
  const std::array<NurbsSurface, 2> bases{lower().surface, upper().surface};
  const EnergyWeights w;
  const Tension t{0.4, 0.7};
  // One span across leaves no rows between the two held next to the curves.
  for (const int spans : {1, 2, 4}) {
    const BlendNet initial = initial_blends(c, bases, t, spans);
    const OptimizedBlends found = BlendSystem(c.segments, spans, w, EnergyTarget::kDisplacement, 0.0).optimize(initial, c, bases, t);
    BlendNet start = initial;
    set_boundary_tangents(start, blend_thirds(c, bases), t);
    const int rows = initial.rows(), inner = rows - 2, columns = initial.columns();
    auto unknown = [&](int col, int l) { return ((col % columns + columns) % columns) * inner + l - 1; };
    const int n = columns * inner;
    // The energy: every blend's own (the same basis), over the inner rows.
    const Eigen::MatrixXd local = Eigen::MatrixXd(thin_plate_matrix(initial.piece(0), w));
    std::vector<Eigen::Triplet<double>> energy;
    for (int j = 0; j < initial.pieces(); ++j) {
      for (int r = 0; r < 4 * rows; ++r) {
        for (int q = 0; q < 4 * rows; ++q) {
          if (r % rows == 0 || r % rows == rows - 1 || q % rows == 0 || q % rows == rows - 1) continue;
          energy.emplace_back(unknown(3 * j + r / rows, r % rows), unknown(3 * j + q / rows, q % rows), local(r, q));
        }
      }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(energy.begin(), energy.end());
    Eigen::MatrixXd x0(n, 3);
    for (int col = 0; col < columns; ++col) {
      for (int l = 1; l <= inner; ++l) x0.row(unknown(col, l)) = start.at(col, l).transpose();
    }
    // C1 across every blend boundary, row by row (eq. 13); G1 at every blend's first column (eq. 18-19).
    std::vector<Eigen::Triplet<double>> rows_of_b;
    std::vector<Eigen::RowVector3d> rhs;
    for (int j = 0; j < initial.pieces(); ++j) {
      for (int l = 1; l <= inner; ++l) {
        const int r = static_cast<int>(rhs.size());
        rows_of_b.emplace_back(r, unknown(3 * j - 1, l), 1.0);
        rows_of_b.emplace_back(r, unknown(3 * j + 1, l), 1.0);
        rows_of_b.emplace_back(r, unknown(3 * j, l), -2.0);
        rhs.push_back(Eigen::RowVector3d::Zero());
      }
      for (int side = 0; side < 2; ++side) {
        const Vec3 v = outward_derivative(bases[static_cast<std::size_t>(side)], c.base[static_cast<std::size_t>(side)], j / 3.0);
        const Vec3 g = initial.at(3 * j, side == 0 ? 0 : rows - 1) + (side == 0 ? t.w1 : t.w2) / (3.0 * spans) * v;
        rows_of_b.emplace_back(static_cast<int>(rhs.size()), unknown(3 * j, side == 0 ? 1 : inner), 1.0);
        rhs.push_back(g.transpose());
      }
    }
    Eigen::SparseMatrix<double> b(static_cast<int>(rhs.size()), n);
    b.setFromTriplets(rows_of_b.begin(), rows_of_b.end());
    Eigen::MatrixXd b_values(static_cast<int>(rhs.size()), 3);
    for (std::size_t r = 0; r < rhs.size(); ++r) b_values.row(static_cast<Eigen::Index>(r)) = rhs[r];
    const ConstrainedSolution general =
        constrained_minimum(a, x0, b, b_values, {}, [](int r) { return "constraint " + std::to_string(r); });
    double off = 0.0;
    for (int col = 0; col < columns; ++col) {
      for (int l = 1; l <= inner; ++l) off = std::max(off, (found.net.at(col, l) - general.x.row(unknown(col, l)).transpose()).norm());
    }
    EXPECT_LE(off, 1e-9) << "of " << n << " unknowns, " << spans << " spans";
    EXPECT_EQ(general.dropped, 0) << spans << " spans";
    EXPECT_NEAR(found.energy, thin_plate_energy(a, general.x - x0), 1e-9 * found.energy) << spans << " spans";
  }
}

TEST(Connection, TensionScalesTheCrossTangentsAndTheGuidelineWarns) {
  ConnectOptions o;
  o.tension = {0.1, 0.1};
  const Connection soft = connect_faces(lower(), upper(), o);
  o.tension = {1.0, 1.0};
  const Connection stiff = connect_faces(lower(), upper(), o);
  // At a G1 point (the start of blend 1) the cross tangent is w times the face's derivative.
  const double rs = soft.surface.evaluate_d1(1.0, 0.0).dv.norm(), rt = stiff.surface.evaluate_d1(1.0, 0.0).dv.norm();
  EXPECT_NEAR(rt / rs, 10.0, 1e-6);
  // Faces a hair apart: w = 1 breaks w1 D0 + w2 D1 <= 3 Hs.
  BaseFace near = upper();
  near.surface = sheet(0.25, -0.2, 0.0);
  const Connection tight = connect_faces(lower(), near, o);
  EXPECT_NE(tight.warning.find("guideline"), std::string::npos) << tight.warning;
  for (const Tension bad : {Tension{0.0, 0.5}, Tension{0.5, 1.5}}) {
    ConnectOptions b;
    b.tension = bad;
    EXPECT_THROW(connect_faces(lower(), upper(), b), Error);
  }
}

TEST(Connection, TheShellIsLinkedAndOpenOnlyAtTheFacesOuterLoops) {
  auto face = [](const NurbsSurface& s, const Vec2& c, double r, bool reversed) {
    const std::vector<Vec2> frame{{-1.9, -1.9}, {1.9, -1.9}, {1.9, 1.9}, {-1.9, 1.9}};
    TrimmedPatch p = trim_surface(s, {{closed_polygon(frame), TrimRole::kIsland}, {circle_curve(c, r), TrimRole::kLake}}, 1e-9);
    p.reversed = reversed;
    return p;
  };
  const TrimmedPatch a = face(sheet(0.0, 0.3, 0.0), Vec2(0.1, 0), 1.0, false);
  const TrimmedPatch b = face(sheet(3.0, -0.2, 0.2), Vec2(0, 0.2), 0.7, true);
  // The faces as given (their fitted curves hold them) and, as the seed has it, deformed.
  for (const FaceDeformation mode : {FaceDeformation::kWhereNeeded, FaceDeformation::kAlways}) {
    const std::string what = mode == FaceDeformation::kAlways ? "deformed" : "as given";
    ConnectOptions o;
    o.deformation = mode;
    const Connection c = connect_faces(base_face(a, 1, 8, "a"), base_face(b, 1, 8, "b"), o);
    const Solid shell = connection_shell(c, a, 1, b, 1, 1e-6);
    ASSERT_EQ(shell.patches().size(), 3u) << what;
    int open = 0;
    for (const Defect& d : check(shell, Tolerance{1e-6})) {
      EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << what << ": " << d.message;
      ++open;
    }
    EXPECT_EQ(open, 2) << what;
    // The outer frames, where the faces would meet their neighbours, did not move.
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(c.bases[k].deformed, mode == FaceDeformation::kAlways) << what << ", face " << k;
      if (mode == FaceDeformation::kAlways) {
        EXPECT_GT(c.bases[k].displacement, 1e-6) << "face " << k;
      }
      EXPECT_LE(c.bases[k].held_displacement, 1e-12) << what << ", face " << k;
    }
  }
}


// An elliptic cylinder of half-axes a and b about the axis `axis` through `base`, `height`
// long, closed in u: the periodic cubic through 16 points of the ellipse (so nearly an
// ellipse), extruded by a cubic over 4 spans in v (v over [0, 1]). Its normal points out.
NurbsSurface elliptic_cylinder(double a, double b, double height, const Vec3& base, const Vec3& axis) {
  const Vec3 z = axis.normalized();
  const Vec3 x = z.cross(std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(z).normalized();
  const Vec3 y = z.cross(x);
  std::vector<Vec3> ring;
  for (int k = 0; k < 16; ++k) ring.push_back(base + a * std::cos(2 * kPi * k / 16) * x + b * std::sin(2 * kPi * k / 16) * y);
  return geom::extrusion(geom::interpolate_cubic<3>(ring, true), height * z, 3, 4);
}

// A loop once around the cylinder at height h (a wobble of `wobble` in v), run so that the
// kept part is below it (`below`) or above it.
BaseFace around(const NurbsSurface& s, double h, double wobble, bool below) {
  BaseFace f{.surface = s, .reversed = false, .polygon = {}, .period_u = s.last_u() - s.first_u()};
  const int count = 40;
  for (int k = 0; k <= count; ++k) {
    const double turn = static_cast<double>(k) / count;
    const double u = below ? s.last_u() - turn * f.period_u : s.first_u() + turn * f.period_u;
    f.polygon.emplace_back(u, h + wobble * std::sin(4 * kPi * turn));
  }
  return f;
}

// Closed in u, C1 across the seam (the one-sided u derivatives agree), at v samples.
void expect_closed_and_smooth(const NurbsSurface& s, const std::string& what) {
  for (int k = 0; k <= 8; ++k) {
    const double v = s.first_v() + (s.last_v() - s.first_v()) * k / 8;
    const geom::SurfaceD1 start = s.evaluate_d1(s.first_u(), v), end = s.evaluate_d1(s.last_u(), v);
    EXPECT_LE((start.point - end.point).norm(), 1e-12) << what << " at v = " << v;
    EXPECT_LE((start.du - end.du).norm(), 1e-9 * start.du.norm()) << what << " at v = " << v;
  }
}

// The deformed face (the first copy of the unrolled one) holds the curve wherever it runs.
double gap_on_closed_face(const NurbsSurface& face, const CurveOnBase& c, int segments) {
  const double period = face.last_u() - face.first_u();
  double gap = 0.0;
  for (int j = 0; j <= 20 * segments; ++j) {
    const double t = j / 20.0;
    Vec2 uv = c.domain_curve.evaluate(t);
    uv.x() -= period * std::floor((uv.x() - face.first_u()) / period);
    gap = std::max(gap, (face.evaluate(uv.x(), uv.y()) - c.curve.evaluate(t)).norm());
  }
  return gap;
}

TEST(Connection, AnEllipticCylindersEndToABentFace) {
  // The seed's second case: an elliptic cylinder connected with a bent surface, w = 0.33.
  const BaseFace cylinder = around(elliptic_cylinder(0.6, 0.4, 1.5, Vec3(0, 0.1, 0), Vec3::UnitZ()), 0.8, 0.03, true);
  ConnectOptions o;
  o.tension = {0.33, 0.33};
  // The seed's deformation, to check what it keeps (left to itself the fit holds both faces).
  ConnectOptions deforming = o;
  deforming.deformation = FaceDeformation::kAlways;
  const Connection as_given = connect_faces(cylinder, upper(), o);
  EXPECT_FALSE(as_given.bases[0].deformed);
  EXPECT_EQ(as_given.bases[0].surface.homogeneous_points(), cylinder.surface.homogeneous_points());
  EXPECT_LE(as_given.quality.g0_max, 1e-7 * model_size());
  EXPECT_LE(as_given.quality.g1_constraint_degrees, 1e-6);
  const Connection c = connect_faces(cylinder, upper(), deforming);
  const ConnectionQuality& q = c.quality;
  EXPECT_EQ(c.curves.base[0].drift.x(), -cylinder.period_u);
  EXPECT_LE(q.g0_max, 1e-7 * model_size());
  EXPECT_LE(q.g1_constraint_degrees, 1e-6);
  EXPECT_LE(q.g1_max_degrees, 0.5);
  EXPECT_LE(q.interior_c1, 1e-9);
  EXPECT_TRUE(c.warning.empty()) << c.warning;
  // The cylinder deformed is still closed and smooth across its seam, and holds its curve.
  const NurbsSurface& deformed = c.bases[0].surface;
  EXPECT_EQ(deformed.last_u() - deformed.first_u(), cylinder.period_u);
  expect_closed_and_smooth(deformed, "the deformed cylinder");
  EXPECT_GT(c.bases[0].displacement, 0.0);
  EXPECT_LE(c.bases[0].displacement, 1e-3);
  EXPECT_LE(gap_on_closed_face(deformed, c.curves.base[0], c.curves.segments), 2e-7 * model_size());
  // The connection runs from the cylinder up to the sheet.
  EXPECT_LT(c.surface.evaluate(0.0, 0.0).z(), 1.4);
  EXPECT_GT(c.surface.evaluate(0.0, 1.0).z(), 2.5);
  // The shell: the cylinder trimmed below its curve (across the seam), the connection, the
  // sheet; linked, open only at the cylinder's bottom and the sheet's outer loop.
  const NurbsSurface& w = cylinder.surface;
  const std::vector<Vec2> whole{{w.first_u(), w.first_v()}, {w.last_u(), w.first_v()}, {w.last_u(), w.last_v()}, {w.first_u(), w.last_v()}};
  const TrimmedPatch wall = trim_surface(w, {{closed_polygon(whole), TrimRole::kIsland}}, 1e-9);
  const std::vector<Vec2> frame{{-1.9, -1.9}, {1.9, -1.9}, {1.9, 1.9}, {-1.9, 1.9}};
  TrimmedPatch sheet_face =
      trim_surface(upper().surface, {{closed_polygon(frame), TrimRole::kIsland}, {circle_curve(Vec2(0, 0.2), 0.7), TrimRole::kLake}}, 1e-9);
  sheet_face.reversed = true;
  const Connection linked = connect_faces(cylinder, base_face(sheet_face, 1, 8, "sheet"), deforming);
  const Solid shell = connection_shell(linked, wall, 0, sheet_face, 1, 1e-6);
  ASSERT_EQ(shell.patches().size(), 3u);
  std::vector<std::string> open;
  for (const Defect& d : check(shell, Tolerance{1e-6})) {
    EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << d.message;
    open.push_back(d.message);
  }
  EXPECT_EQ(open.size(), 2u) << ::testing::PrintToString(open);
  // The kept part of the cylinder is below the curve (v = 0.8 +- 0.03), all the way round.
  const TrimmedPatch& kept = shell.patches()[0];
  EXPECT_EQ(kept.surface.last_u() - kept.surface.first_u(), cylinder.period_u);
  for (int k = 0; k < 12; ++k) {
    const double u = kept.surface.first_u() + cylinder.period_u * (k + 0.5) / 12;
    EXPECT_EQ(kept.region.classify(Vec2(u, 0.7), 1e-9), Containment::kIn) << "u = " << u;
    EXPECT_EQ(kept.region.classify(Vec2(u, 0.9), 1e-9), Containment::kOut) << "u = " << u;
  }
}

TEST(Connection, AWallsFarEndIsKeptWhereItIsNotAnIsoLine) {
  // A tube's wall cut obliquely at the bottom, its upper end (wobbling) connected with the sheet:
  // the shell keeps the wall between the connection curve and its own oblique lower end.
  const NurbsSurface w = elliptic_cylinder(0.6, 0.4, 1.5, Vec3(0, 0.1, 0), Vec3::UnitZ());
  const double u0 = w.first_u(), period = w.last_u() - w.first_u();
  const double v0 = w.first_v(), height = w.last_v() - w.first_v();
  auto bottom = [&](double u) { return v0 + height * (0.3 + 0.1 * std::sin(2 * kPi * (u - u0) / period)); };
  auto top = [&](double u) { return v0 + height * (0.8 + 0.03 * std::sin(4 * kPi * (u - u0) / period)); };
  // Counter-clockwise: the bottom towards +u, the seam up, the top back, the seam down.
  std::vector<Vec2> boundary;
  const int count = 24;
  for (int k = 0; k <= count; ++k) boundary.emplace_back(u0 + period * k / count, bottom(u0 + period * k / count));
  for (int k = count; k >= 0; --k) boundary.emplace_back(u0 + period * k / count, top(u0 + period * k / count));
  const TrimmedPatch wall = trim_surface(w, {{closed_polygon(boundary), TrimRole::kIsland}}, 1e-9);
  const std::vector<std::vector<geom::NurbsCurve2>> ends = end_paths(wall, 0);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].size(), static_cast<std::size_t>(count));
  const std::vector<Vec2> frame{{-1.9, -1.9}, {1.9, -1.9}, {1.9, 1.9}, {-1.9, 1.9}};
  TrimmedPatch sheet_face =
      trim_surface(upper().surface, {{closed_polygon(frame), TrimRole::kIsland}, {circle_curve(Vec2(0, 0.2), 0.7), TrimRole::kLake}}, 1e-9);
  sheet_face.reversed = true;
  const auto [near, sheet] = facing(ends_around(wall, 0, 8), {base_face(sheet_face, 1, 8, "sheet")});
  EXPECT_NEAR(near.polygon.front().y(), top(near.polygon.front().x()), 1e-9);  // the upper end faces the sheet
  ConnectOptions o;
  o.tension = {0.33, 0.33};
  o.deformation = FaceDeformation::kAlways;  // the oblique end held while the wall deforms
  const Connection c = connect_faces(near, sheet, o);
  EXPECT_LE(c.quality.g0_max, 1e-7 * model_size());
  EXPECT_LE(c.quality.g1_constraint_degrees, 1e-6);
  EXPECT_LE(c.bases[0].held_displacement, 1e-12);  // the oblique end did not move
  EXPECT_GT(c.bases[0].displacement, 1e-7);
  const Solid shell = connection_shell(c, wall, 0, sheet_face, 1, 1e-6);
  ASSERT_EQ(shell.patches().size(), 3u);
  for (const Defect& d : check(shell, Tolerance{1e-6})) EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << d.message;
  // Kept: above the oblique end and below the curve, all the way round (with the old strip down
  // to the domain's end, the points below the oblique end were kept too).
  const TrimmedPatch& kept = shell.patches()[0];
  for (int k = 0; k < 16; ++k) {
    const double u = u0 + period * (k + 0.5) / 16;
    EXPECT_EQ(kept.region.classify(Vec2(u, bottom(u) + 0.03 * height), 1e-9), Containment::kIn) << "u = " << u;
    EXPECT_EQ(kept.region.classify(Vec2(u, bottom(u) - 0.03 * height), 1e-9), Containment::kOut) << "u = " << u;
    EXPECT_EQ(kept.region.classify(Vec2(u, top(u) + 0.05 * height), 1e-9), Containment::kOut) << "u = " << u;
  }
}

// The largest relative jump of the u derivative across the interior u knots of full
// multiplicity of `s` (by differences), at v samples; 0 where it has none.
double largest_kink_in_u(const NurbsSurface& s) {
  double jump = 0.0;
  const std::vector<double>& k = s.knots_u();
  for (std::size_t r = 1; r + 1 < k.size(); ++r) {
    const double knot = k[r];
    if (!(knot > s.first_u() && knot < s.last_u()) || k[r - 1] == knot || geom::multiplicity(k, knot) < s.degree_u()) continue;
    const double h = 1e-7;
    for (int j = 0; j <= 20; ++j) {
      const double v = s.first_v() + (s.last_v() - s.first_v()) * j / 20;
      const Vec3 at = s.evaluate(knot, v);
      const Vec3 left = (at - s.evaluate(knot - h, v)) / h, right = (s.evaluate(knot + h, v) - at) / h;
      jump = std::max(jump, (right - left).norm() / right.norm());
    }
  }
  return jump;
}

// An exact elliptic cylinder (a rational circle of four quarter arcs, scaled): its quarter
// knots are twofold, and the deformation must keep it as smooth across them as across its
// seam.
TEST(Connection, ARationalCylindersQuarterKnotsStaySmooth) {
  const Vec3 base(0, 0.1, 0);
  geom::NurbsCurve3 ring = geom::circle<3>(base, Vec3::UnitX(), Vec3::UnitY(), 1.0);
  std::vector<Vec3> points = ring.control_points();
  for (Vec3& p : points) p = base + Vec3(0.6 * (p - base).x(), 0.4 * (p - base).y(), 0.0);
  ring = geom::NurbsCurve3(ring.degree(), ring.knots(), points, ring.weights());
  const NurbsSurface wall = geom::extrusion(ring, 1.5 * Vec3::UnitZ(), 3, 4);
  ASSERT_TRUE(wall.is_rational());
  const BaseFace cylinder = around(wall, 0.8, 0.03, true);
  ConnectOptions o;
  o.tension = {0.33, 0.33};
  o.deformation = FaceDeformation::kAlways;
  const Connection c = connect_faces(cylinder, upper(), o);
  EXPECT_LE(c.quality.g0_max, 1e-7 * model_size());
  EXPECT_LE(c.quality.g1_constraint_degrees, 1e-6);
  const NurbsSurface& deformed = c.bases[0].surface;
  EXPECT_GT(c.bases[0].displacement, 1e-5);
  expect_closed_and_smooth(deformed, "the deformed rational cylinder");
  EXPECT_LE(largest_kink_in_u(wall), 1e-5);  // the exact ellipse, before
  EXPECT_LE(largest_kink_in_u(deformed), 1e-5);
}

TEST(Connection, TwoEllipticCylindersOfDifferentOrientationsAtTwoTensions) {
  // The seed's third case: w = 0.1 and w = 1.0 (the larger, the fuller the connection).
  const BaseFace lower_end = around(elliptic_cylinder(0.6, 0.4, 1.5, Vec3::Zero(), Vec3::UnitZ()), 0.85, 0.0, true);
  const BaseFace upper_end = around(elliptic_cylinder(0.5, 0.35, 1.5, Vec3(0.3, 0, 3.0), Vec3(0.3, 0.2, 1.0)), 0.2, 0.0, false);
  std::array<double, 2> bulge{};
  for (int k = 0; k < 2; ++k) {
    ConnectOptions o;
    o.tension = k == 0 ? Tension{0.1, 0.1} : Tension{1.0, 1.0};
    const Connection c = connect_faces(lower_end, upper_end, o);
    EXPECT_LE(c.quality.g0_max, 1e-7 * model_size()) << "w " << o.tension.w1;
    EXPECT_LE(c.quality.g1_constraint_degrees, 1e-6) << "w " << o.tension.w1;
    EXPECT_LE(c.quality.g1_max_degrees, 0.5) << "w " << o.tension.w1;
    EXPECT_LE(c.quality.interior_c1, 1e-9) << "w " << o.tension.w1;
    for (const DeformedBase& b : c.bases) expect_closed_and_smooth(b.surface, "a deformed cylinder");
    // How far the connection's middle strays from the straight line between its ends.
    for (int i = 0; i < c.net.pieces(); ++i) {
      const geom::NurbsSurface p = c.net.piece(i);
      const Vec3 a = p.evaluate(0.5, 0.0), b = p.evaluate(0.5, 1.0), m = p.evaluate(0.5, 0.5);
      bulge[static_cast<std::size_t>(k)] = std::max(bulge[static_cast<std::size_t>(k)], geom::distance_to_segment(m, a, b));
    }
  }
  EXPECT_GT(bulge[1], bulge[0]);
}

}  // namespace
}  // namespace brep::connect
