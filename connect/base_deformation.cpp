#include "connect/base_deformation.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include <Eigen/SparseCholesky>

#include "base/error.hpp"
#include "connect/block_band_cholesky.hpp"
#include "connect/knot_continuity.hpp"
#include "connect/rational_basis.hpp"
#include "connect/unrolled_face.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"

namespace brep::connect {

namespace {

using geom::NurbsSurface;

// How far the curve conditions outweigh the energy (relative to their traces).
constexpr double kPenalty = 1e3;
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

// Points of the curve with their domain images, taken once: the surface is refined and
// deformed under them round after round.
struct CurveSample {
  Vec2 uv;
  Vec3 point;
  double weight = 0.0;  // quadrature weight (0 for the gap's samples)
};

// Gauss-Legendre on quarters of unit parameter steps (the integrand has kinks where the curve
// crosses knot lines).
std::vector<CurveSample> quadrature_samples(const NurbsSurface& s, const geom::NurbsCurve3& c, const geom::NurbsCurve2& d) {
  const geom::QuadratureRule rule = geom::gauss_legendre(6);
  const double t0 = c.first_param(), t1 = c.last_param();
  const int pieces = std::max(4, static_cast<int>(std::ceil(4 * (t1 - t0))));
  std::vector<CurveSample> out;
  out.reserve(static_cast<std::size_t>(pieces) * rule.nodes.size());
  for (int k = 0; k < pieces; ++k) {
    const double a = t0 + (t1 - t0) * k / pieces, len = (t1 - t0) / pieces;
    for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
      const double at = a + len * rule.nodes[q];
      out.push_back({clamped(s, d.evaluate(at)), c.evaluate(at), len * rule.weights[q]});
    }
  }
  return out;
}

std::vector<CurveSample> gap_samples(const NurbsSurface& s, const geom::NurbsCurve3& c, const geom::NurbsCurve2& d,
                                     int per_span) {
  const int n = std::max(8, static_cast<int>(std::ceil(per_span * (c.last_param() - c.first_param()))));
  std::vector<CurveSample> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double t = c.first_param() + (c.last_param() - c.first_param()) * k / n;
    out.push_back({clamped(s, d.evaluate(t)), c.evaluate(t), 0.0});
  }
  return out;
}

// The Celniker-Welch conditions sum_l (int R_j R_l dt) Q_l = int R_j C dt, the gradient of
// the curve's squared distance from the surface: G Q = m.
struct Gram {
  Eigen::SparseMatrix<double> g;
  Eigen::MatrixXd moments;
};

// Consecutive quadrature points mostly fall in one knot span: its basis functions' products are
// summed in a dense block and written out once per run of points in it.
struct SpanBlock {
  std::vector<int> index;
  Eigen::MatrixXd products;

  void flush(std::vector<Eigen::Triplet<double>>& t) {
    for (std::size_t x = 0; x < index.size(); ++x) {
      for (std::size_t y = 0; y < index.size(); ++y) {
        const double p = products(static_cast<Eigen::Index>(x), static_cast<Eigen::Index>(y));
        if (p != 0.0) t.emplace_back(index[x], index[y], p);
      }
    }
    index.clear();
  }
};

Gram gram_conditions(const NurbsSurface& s, const std::vector<CurveSample>& samples) {
  const int n = s.count_u() * s.count_v();
  std::vector<Eigen::Triplet<double>> t;
  Gram out{.g = Eigen::SparseMatrix<double>(n, n), .moments = Eigen::MatrixXd::Zero(n, 3)};
  RationalBasis r;
  SpanBlock block;
  for (const CurveSample& sample : samples) {
    rational_basis_values(s, sample.uv.x(), sample.uv.y(), r);
    if (block.index != r.index) {
      block.flush(t);
      block.index = r.index;
      block.products.setZero(static_cast<Eigen::Index>(r.index.size()), static_cast<Eigen::Index>(r.index.size()));
    }
    const Eigen::Map<const Eigen::VectorXd> value(r.value.data(), static_cast<Eigen::Index>(r.value.size()));
    block.products.noalias() += sample.weight * value * value.transpose();
    for (std::size_t x = 0; x < r.index.size(); ++x) {
      out.moments.row(r.index[x]) += sample.weight * r.value[x] * sample.point.transpose();
    }
  }
  block.flush(t);
  out.g.setFromTriplets(t.begin(), t.end());
  return out;
}

struct Gap {
  double largest = 0.0;
  std::set<double> refine_u, refine_v;  // midpoints of the spans where it is too large
};

Gap measure_gap(const NurbsSurface& s, const std::vector<CurveSample>& samples, double tolerance) {
  Gap g;
  for (const CurveSample& sample : samples) {
    const Vec2& uv = sample.uv;
    const double e = (s.evaluate(uv.x(), uv.y()) - sample.point).norm();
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

// min 1/2 x^T K x - f^T x.
Eigen::MatrixXd free_minimum(const Eigen::SparseMatrix<double>& k, const Eigen::MatrixXd& f) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  if (solver.info() != Eigen::Success) {
    throw Error(ErrorCode::kSingular, "deforming a base surface: the energy and curve conditions are singular");
  }
  Eigen::MatrixXd x = solver.solve(f);
  if (!x.allFinite()) throw Error(ErrorCode::kSingular, "deforming a base surface: the solve failed");
  return x;
}

// The same in blocks of the net's shorter rows (BlockBandCholesky), K over a net of `rows` x
// `columns` unknowns: unknown i * columns + j is in row i, or, where the net is longer the
// other way, renumbered j * rows + i.
Eigen::MatrixXd net_minimum(int rows, int columns, const Eigen::SparseMatrix<double>& k, const Eigen::MatrixXd& f) {
  auto solved = [](const Eigen::SparseMatrix<double>& m, int block, const Eigen::MatrixXd& rhs) {
    const BlockBandCholesky solver(m, block);
    if (!solver.ok()) {
      throw Error(ErrorCode::kSingular, "deforming a base surface: the energy and curve conditions are singular");
    }
    return solver.solve(rhs);
  };
  if (columns <= rows) return solved(k, columns, f);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> turn(rows * columns);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < columns; ++j) turn.indices()[i * columns + j] = j * rows + i;
  }
  Eigen::SparseMatrix<double> turned;
  turned = k.twistedBy(turn);
  return turn.inverse() * solved(turned, rows, turn * f);
}

// The same with the control points at knots of full multiplicity following their neighbours
// (knot_continuity_map), so that the surface stays as smooth there as it was: over their
// displacements from x0.
Eigen::MatrixXd smooth_minimum(const NurbsSurface& s, const Eigen::SparseMatrix<double>& k, const Eigen::MatrixXd& f,
                               const Eigen::MatrixXd& x0) {
  const KnotContinuityMap m = knot_continuity_map(s);
  if (m.empty()) return net_minimum(s.count_u(), s.count_v(), k, f);
  const Eigen::SparseMatrix<double> mt = m.map.transpose();
  const Eigen::SparseMatrix<double> reduced = mt * k * m.map;
  return x0 + m.map * net_minimum(m.rows, m.columns, reduced, mt * (f - k * x0));
}

// The same over the control points an unrolled surface can take and stay one closed face
// (unrolled_map): x = M r + o, min over r.
Eigen::MatrixXd unrolled_minimum(const NurbsSurface& s, const Eigen::SparseMatrix<double>& k, const Eigen::MatrixXd& f) {
  const UnrolledMap m = unrolled_map(s);
  const Eigen::SparseMatrix<double> mt = m.map.transpose();
  const Eigen::SparseMatrix<double> reduced = mt * k * m.map;
  return m.map * free_minimum(reduced, mt * (f - k * m.offset)) + m.offset;
}

// Refining where the curve crosses, midpoints of those spans, on the twin copy too for an
// unrolled surface.
NurbsSurface refined_at(const NurbsSurface& s, const std::set<double>& u, const std::set<double>& v, double period_u) {
  const std::vector<double> ku(u.begin(), u.end()), kv(v.begin(), v.end());
  return geom::refine_knots(geom::refine_knots(s, geom::Direction::kU, period_u > 0.0 ? twin_knots(s, period_u, ku) : ku),
                            geom::Direction::kV, kv);
}

// The net split, before the first deformation, until no span the curve crosses is wider than
// kSpanPerSegment x the domain length of the curve's segment there: a net much coarser than the
// curve cannot hold it (its gap stays where it was for the first rounds), and solving on it
// would be wasted.
NurbsSurface presized(const NurbsSurface& s, const geom::NurbsCurve2& d, double period_u) {
  constexpr double kSpanPerSegment = 4.0;
  constexpr int kMostSplits = 12;
  std::vector<double> breaks{d.first_param()};
  for (double t : geom::interior_breaks(d.knots(), d.degree())) breaks.push_back(t);
  breaks.push_back(d.last_param());
  NurbsSurface out = s;
  for (int split = 0; split < kMostSplits; ++split) {
    std::set<double> u, v;
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      const Vec2 a = clamped(out, d.evaluate(breaks[k])), b = clamped(out, d.evaluate(breaks[k + 1]));
      const Vec2 mid = clamped(out, d.evaluate(0.5 * (breaks[k] + breaks[k + 1])));
      const double widest = kSpanPerSegment * (b - a).norm();
      const int su = geom::find_span(out.knots_u(), out.degree_u(), mid.x());
      const int sv = geom::find_span(out.knots_v(), out.degree_v(), mid.y());
      const double u0 = out.knots_u()[static_cast<std::size_t>(su)], u1 = out.knots_u()[static_cast<std::size_t>(su) + 1];
      const double v0 = out.knots_v()[static_cast<std::size_t>(sv)], v1 = out.knots_v()[static_cast<std::size_t>(sv) + 1];
      if (u1 - u0 > widest) u.insert(0.5 * (u0 + u1));
      if (v1 - v0 > widest) v.insert(0.5 * (v0 + v1));
    }
    if (u.empty() && v.empty()) break;
    out = refined_at(out, u, v, period_u);
  }
  return out;
}

}  // namespace

DeformedBase deform_to_contain(const NurbsSurface& surface, const geom::NurbsCurve3& curve,
                               const geom::NurbsCurve2& domain_curve, const DeformationOptions& options) {
  NurbsSurface refined = presized(surface, domain_curve, options.period_u);
  DeformedBase out{.surface = surface};
  const std::vector<CurveSample> quadrature = quadrature_samples(surface, curve, domain_curve);
  const std::vector<CurveSample> checks = gap_samples(surface, curve, domain_curve, options.samples_per_span);
  for (int round = 0;; ++round) {
    const Eigen::SparseMatrix<double> a = thin_plate_matrix(refined, options.weights);
    const Gram g = gram_conditions(refined, quadrature);
    const Eigen::MatrixXd x0 = control_points(refined);
    // The conditions as a penalty weighted far above the energy: the constrained minimum in the
    // limit, and directions the curve hardly sees are left to the energy instead of being
    // fitted to rounding errors (a hard constraint would send their control points away).
    const double mu = kPenalty * a.diagonal().sum() / std::max(g.g.diagonal().sum(), 1e-300);
    const Eigen::SparseMatrix<double> k = a + mu * g.g;
    const Eigen::MatrixXd f = a * x0 + mu * g.moments;
    const Eigen::MatrixXd x = options.period_u > 0.0 ? unrolled_minimum(refined, k, f) : smooth_minimum(refined, k, f, x0);
    out.surface = with_points(refined, x);
    out.energy = thin_plate_energy(a, x - x0);
    out.refinements = round;
    const Gap gap = measure_gap(out.surface, checks, options.tolerance);
    out.gap = gap.largest;
    if (gap.largest <= options.tolerance || round >= options.max_refinements) break;
    refined = refined_at(refined, gap.refine_u, gap.refine_v, options.period_u);
  }
  out.displacement = largest_displacement(surface, out.surface);
  return out;
}

}  // namespace brep::connect
