#include "connect/base_deformation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <set>

#include <fmt/format.h>

#include <Eigen/SparseCholesky>

#include "base/error.hpp"
#include "connect/block_band_cholesky.hpp"
#include "connect/knot_continuity.hpp"
#include "connect/rational_basis.hpp"
#include "connect/unrolled_face.hpp"
#include "geom/bounds.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/knot_vector.hpp"
#include "geom/splitting.hpp"

namespace brep::connect {

namespace {

using geom::NurbsSurface;

// How far the curve conditions outweigh the energy (relative to their diagonals, see penalty).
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

// The Celniker-Welch integrals along the curve by Gauss-Legendre on quarters of unit parameter
// steps, taken once. Where the net grows finer than that, a quarter that crosses two or more of
// its knot lines in a direction is cut where it crosses them, each cut piece getting a rule of
// its own: a net with more control points than samples near the curve leaves the fit there to
// the energy, and the gap stalls above the tolerance (a polynomial face with a full knot,
// BaseDeformation.APolynomialFullKnotStaysSmooth: 4e-7 after eight rounds).
class CurveQuadrature {
 public:
  CurveQuadrature(const NurbsSurface& s, const geom::NurbsCurve3& c, const geom::NurbsCurve2& d)
      : s_(s), c_(c), d_(d), rule_(geom::gauss_legendre(6)) {
    const double t0 = c.first_param(), t1 = c.last_param();
    const int count = std::max(4, static_cast<int>(std::ceil(4 * (t1 - t0))));
    for (int k = 0; k < count; ++k) {
      Quarter q{.a = t0 + (t1 - t0) * k / count, .b = t0 + (t1 - t0) * (k + 1) / count, .probes = {}, .samples = {}};
      for (int p = 0; p < 3; ++p) q.probes[static_cast<std::size_t>(p)] = domain_point(q.a + (q.b - q.a) * p / 2);
      integrate(q.a, q.b, q.samples);
      quarters_.push_back(std::move(q));
    }
  }

  // The samples on `net` (the surface refined: the same domain).
  std::vector<CurveSample> samples(const NurbsSurface& net) const {
    std::vector<CurveSample> out;
    out.reserve(quarters_.size() * rule_.nodes.size());
    for (const Quarter& q : quarters_) {
      const Spans first = spans_of(net, q.probes[0]), middle = spans_of(net, q.probes[1]), last = spans_of(net, q.probes[2]);
      if (apart(first, middle) < 2 && apart(middle, last) < 2) {
        out.insert(out.end(), q.samples.begin(), q.samples.end());
      } else {
        cut(net, q.a, q.b, out);
      }
    }
    return out;
  }

 private:
  using Spans = std::pair<int, int>;
  struct Quarter {
    double a, b;
    std::array<Vec2, 3> probes;  // the domain points at a, the middle, b
    std::vector<CurveSample> samples;
  };

  Vec2 domain_point(double t) const { return clamped(s_, d_.evaluate(t)); }
  static Spans spans_of(const NurbsSurface& net, const Vec2& uv) {
    return {geom::find_span(net.knots_u(), net.degree_u(), uv.x()), geom::find_span(net.knots_v(), net.degree_v(), uv.y())};
  }
  static int apart(const Spans& x, const Spans& y) { return std::max(std::abs(x.first - y.first), std::abs(x.second - y.second)); }

  void integrate(double a, double b, std::vector<CurveSample>& out) const {
    for (std::size_t q = 0; q < rule_.nodes.size(); ++q) {
      const double at = a + (b - a) * rule_.nodes[q];
      out.push_back({domain_point(at), c_.evaluate(at), (b - a) * rule_.weights[q]});
    }
  }

  // [a, b] cut at every change of span found between kProbes probes, each by bisection.
  void cut(const NurbsSurface& net, double a, double b, std::vector<CurveSample>& out) const {
    constexpr int kProbes = 4;
    constexpr int kBisections = 12;     // a crossing placed within 2^-12 of a probe's step
    constexpr int kMostCrossings = 64;  // per probe's step (a curve along a knot line flickers)
    auto spans_at = [&](double t) { return spans_of(net, domain_point(t)); };
    double from = a;
    Spans spans = spans_at(a);
    for (int probe = 1; probe <= kProbes; ++probe) {
      const double to = a + (b - a) * probe / kProbes;
      for (int crossing = 0; crossing < kMostCrossings && spans_at(to) != spans; ++crossing) {
        double low = from, high = to;
        for (int i = 0; i < kBisections; ++i) {
          const double mid = 0.5 * (low + high);
          (spans_at(mid) == spans ? low : high) = mid;
        }
        integrate(from, high, out);
        from = high;
        spans = spans_at(high);
      }
    }
    integrate(from, b, out);
  }

  const NurbsSurface& s_;
  const geom::NurbsCurve3& c_;
  const geom::NurbsCurve2& d_;
  geom::QuadratureRule rule_;
  std::vector<Quarter> quarters_;
};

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

// The weight of the curve's conditions against the energy: the constrained minimum in the
// limit, and directions the curve hardly sees are left to the energy instead of being fitted to
// rounding errors (a hard constraint would send their control points away). kPenalty times the
// ratio of the two's diagonals over the control points the curve reaches: over the whole net,
// the refined spans' stiff energy inflated it round by round (to 1e14 on the rational half
// cylinder, BaseDeformation.ACylindersQuarterKnotStaysSmooth) until rounding, not the net,
// decided the gap.
double penalty(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& g) {
  double energy = 0.0, conditions = 0.0;
  for (int k = 0; k < g.outerSize(); ++k) {
    const double c = g.coeff(k, k);
    if (!(c > 0.0)) continue;
    energy += a.coeff(k, k);
    conditions += c;
  }
  return kPenalty * energy / std::max(conditions, 1e-300);
}

// Consecutive quadrature points mostly fall in one knot span: the values of its basis functions
// there are gathered, row by point, and their weighted products summed once per run of points
// in it (one matrix product, not a rank-one update per point).
class SpanRun {
 public:
  const std::vector<int>& index() const { return index_; }
  void start(const std::vector<int>& index) {
    index_ = index;
    values_.clear();
    weighted_points_.clear();
    weights_.clear();
  }
  void add(const RationalBasis& r, const CurveSample& sample) {
    values_.insert(values_.end(), r.value.begin(), r.value.end());
    weights_.push_back(sample.weight);
    for (int c = 0; c < 3; ++c) weighted_points_.push_back(sample.weight * sample.point[c]);
  }
  void flush(std::vector<Eigen::Triplet<double>>& t, Eigen::MatrixXd& moments) const {
    const Eigen::Index m = static_cast<Eigen::Index>(index_.size()), n = static_cast<Eigen::Index>(weights_.size());
    if (n == 0) return;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMajor> v(values_.data(), n, m);
    const Eigen::Map<const RowMajor> wp(weighted_points_.data(), n, 3);
    const Eigen::Map<const Eigen::VectorXd> w(weights_.data(), n);
    const Eigen::MatrixXd products = v.transpose() * w.asDiagonal() * v;
    const Eigen::MatrixXd pulled = v.transpose() * wp;
    for (Eigen::Index x = 0; x < m; ++x) {
      moments.row(index_[static_cast<std::size_t>(x)]) += pulled.row(x);
      for (Eigen::Index y = 0; y < m; ++y) {
        if (products(x, y) != 0.0) t.emplace_back(index_[static_cast<std::size_t>(x)], index_[static_cast<std::size_t>(y)], products(x, y));
      }
    }
  }

 private:
  std::vector<int> index_;
  std::vector<double> values_, weighted_points_, weights_;
};

Gram gram_conditions(const NurbsSurface& s, const std::vector<CurveSample>& samples) {
  const int n = s.count_u() * s.count_v();
  std::vector<Eigen::Triplet<double>> t;
  Gram out{.g = Eigen::SparseMatrix<double>(n, n), .moments = Eigen::MatrixXd::Zero(n, 3)};
  RationalBasis r;
  SpanRun run;
  for (const CurveSample& sample : samples) {
    rational_basis_values(s, sample.uv.x(), sample.uv.y(), r);
    if (run.index() != r.index) {
      run.flush(t, out.moments);
      run.start(r.index);
    }
    run.add(r, sample);
  }
  run.flush(t, out.moments);
  out.g.setFromTriplets(t.begin(), t.end());
  return out;
}

// Why a control point is held (held_points): the trim that holds it runs along v (splitting the
// spans in u moves the supports off it), along u, or both (short pieces); 0 for a free point.
constexpr char kAcrossU = 1, kAcrossV = 2;

struct Gap {
  double largest = 0.0;
  std::set<double> refine_u, refine_v;  // midpoints of the spans to split
};

// Where the gap is too large the spans there are split; and where held control points (see
// held_points) make more than kHeldShare of the surface there, the spans of their supports too:
// they keep the curve off the face, and splitting shrinks the held supports away from the curve
// round by round.
constexpr double kHeldShare = 0.01;
Gap measure_gap(const NurbsSurface& s, const std::vector<CurveSample>& samples, double tolerance,
                const std::vector<char>& held) {
  const int p = s.degree_u(), q = s.degree_v(), cv = s.count_v();
  // Spans first .. last each cut into `pieces` equal ones.
  auto cut = [](const std::vector<double>& knots, int first, int last, int pieces, std::set<double>& out) {
    for (int k = first; k <= last; ++k) {
      const double a = knots[static_cast<std::size_t>(k)], b = knots[static_cast<std::size_t>(k) + 1];
      for (int m = 1; m < pieces && b > a; ++m) out.insert(a + (b - a) * m / pieces);
    }
  };
  Gap g;
  const double halving_gain = std::ldexp(1.0, std::max(p, q) + 1);
  std::vector<double> nu(static_cast<std::size_t>(p) + 1), nv(static_cast<std::size_t>(q) + 1);
  for (const CurveSample& sample : samples) {
    const Vec2& uv = sample.uv;
    const double e = (s.evaluate(uv.x(), uv.y()) - sample.point).norm();
    g.largest = std::max(g.largest, e);
    if (e <= tolerance) continue;
    const int su = geom::find_span(s.knots_u(), p, uv.x());
    const int sv = geom::find_span(s.knots_v(), q, uv.y());
    // Halving a span cuts the gap there by 2^(degree + 1) at best (h^4 for a cubic): farther
    // above the tolerance than that, one halving cannot be enough and the span is cut in four,
    // which saves a round on the larger net.
    const int pieces = e > halving_gain * tolerance ? 4 : 2;
    cut(s.knots_u(), su, su, pieces, g.refine_u);
    cut(s.knots_v(), sv, sv, pieces, g.refine_v);
    // The held points' share of the surface there (polynomial basis, enough to tell).
    geom::basis_functions(s.knots_u(), su, p, uv.x(), nu.data());
    geom::basis_functions(s.knots_v(), sv, q, uv.y(), nv.data());
    double share = 0.0;
    for (int a = 0; a <= p; ++a) {
      for (int b = 0; b <= q; ++b) {
        if (held[static_cast<std::size_t>((su - p + a) * cv + sv - q + b)]) share += nu[static_cast<std::size_t>(a)] * nv[static_cast<std::size_t>(b)];
      }
    }
    if (share <= kHeldShare) continue;
    for (int i = su - p; i <= su; ++i) {
      for (int j = sv - q; j <= sv; ++j) {
        const char why = held[static_cast<std::size_t>(i * cv + j)];
        if (why & kAcrossU) cut(s.knots_u(), i, i + p, 2, g.refine_u);
        if (why & kAcrossV) cut(s.knots_v(), j, j + q, 2, g.refine_v);
      }
    }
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
  if (k.rows() == 0) return Eigen::MatrixXd(0, f.cols());  // nothing free to move
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  if (solver.info() != Eigen::Success) {
    throw Error(ErrorCode::kSingular, "deforming a base surface: the energy and curve conditions are singular");
  }
  Eigen::MatrixXd x = solver.solve(f);
  if (!x.allFinite()) throw Error(ErrorCode::kSingular, "deforming a base surface: the solve failed");
  return x;
}

// The same in blocks of the net's rows (BlockBandCholesky), K over some of the unknowns of a
// net of `rows` x `columns` (`unknowns`, ascending; unknown i * columns + j is in row i), in
// rows along the net's shorter side: where the net is longer the other way they are renumbered
// by j, then i.
Eigen::MatrixXd net_minimum(int rows, int columns, const std::vector<int>& unknowns, const Eigen::SparseMatrix<double>& k,
                            const Eigen::MatrixXd& f) {
  const bool turned = columns > rows;
  auto block_of = [&](int unknown) { return turned ? unknown % columns : unknown / columns; };
  std::vector<int> sizes(static_cast<std::size_t>(turned ? columns : rows), 0);
  for (int u : unknowns) ++sizes[static_cast<std::size_t>(block_of(u))];
  auto solved = [&](const Eigen::SparseMatrix<double>& m, const Eigen::MatrixXd& rhs) {
    const BlockBandCholesky solver(m, sizes);
    if (!solver.ok()) {
      throw Error(ErrorCode::kSingular, "deforming a base surface: the energy and curve conditions are singular");
    }
    return solver.solve(rhs);
  };
  if (!turned) return solved(k, f);
  const int n = static_cast<int>(unknowns.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int x = 0; x < n; ++x) order[static_cast<std::size_t>(x)] = x;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return block_of(unknowns[static_cast<std::size_t>(a)]) < block_of(unknowns[static_cast<std::size_t>(b)]);
  });
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> turn(n);
  for (int x = 0; x < n; ++x) turn.indices()[order[static_cast<std::size_t>(x)]] = x;
  Eigen::SparseMatrix<double> turned_k;
  turned_k = k.twistedBy(turn);
  return turn.inverse() * solved(turned_k, turn * f);
}

// The control points the deformation may move (1, numbered i * count_v + j): those of the
// refined surface whose Greville points lie within `margin` knot spans (distinct knot values) of
// `coarse` (the surface split to the curve's scale, presized) of the spans the curve crosses, and
// those the curve's conditions reach. The band is fixed in the domain whatever the refinement: a
// band of refined rows would narrow round by round and squeeze the displacement into it.
// Control points beyond it stay where they are (the surface beyond moves only as far as the
// moved points' supports reach).
std::vector<char> band_around(const NurbsSurface& coarse, const NurbsSurface& refined, const std::vector<CurveSample>& curve,
                              const Eigen::SparseMatrix<double>& g, int margin) {
  // The coarse net's non-empty spans along one direction, and each span index's place among them.
  struct Spans {
    std::vector<int> index, place;
  };
  auto spans_of = [](const std::vector<double>& knots, int degree, int count) {
    Spans out;
    out.place.assign(static_cast<std::size_t>(count), -1);
    for (int k = degree; k < count; ++k) {
      if (!(knots[static_cast<std::size_t>(k) + 1] > knots[static_cast<std::size_t>(k)])) continue;
      out.place[static_cast<std::size_t>(k)] = static_cast<int>(out.index.size());
      out.index.push_back(k);
    }
    return out;
  };
  const int p = coarse.degree_u(), q = coarse.degree_v();
  const Spans su = spans_of(coarse.knots_u(), p, coarse.count_u()), sv = spans_of(coarse.knots_v(), q, coarse.count_v());
  const int nu = static_cast<int>(su.index.size()), nv = static_cast<int>(sv.index.size());
  std::vector<char> near(static_cast<std::size_t>(nu) * nv, 0);
  auto place_of = [&](const Vec2& uv) {
    return std::pair{su.place[static_cast<std::size_t>(geom::find_span(coarse.knots_u(), p, uv.x()))],
                     sv.place[static_cast<std::size_t>(geom::find_span(coarse.knots_v(), q, uv.y()))]};
  };
  for (const CurveSample& sample : curve) {
    const auto [a0, b0] = place_of(sample.uv);
    for (int a = std::max(0, a0 - margin); a <= std::min(nu - 1, a0 + margin); ++a) {
      for (int b = std::max(0, b0 - margin); b <= std::min(nv - 1, b0 + margin); ++b) near[static_cast<std::size_t>(a * nv + b)] = 1;
    }
  }
  auto greville = [](const std::vector<double>& knots, int degree, int i) {
    double sum = 0.0;
    for (int k = 1; k <= degree; ++k) sum += knots[static_cast<std::size_t>(i + k)];
    return degree > 0 ? sum / degree : knots[static_cast<std::size_t>(i)];
  };
  const int cu = refined.count_u(), cv = refined.count_v();
  std::vector<char> band(static_cast<std::size_t>(cu) * cv, 0);
  for (int i = 0; i < cu; ++i) {
    const double u = greville(refined.knots_u(), refined.degree_u(), i);
    for (int j = 0; j < cv; ++j) {
      const int k = i * cv + j;
      const auto [a, b] = place_of(Vec2(u, greville(refined.knots_v(), refined.degree_v(), j)));
      band[static_cast<std::size_t>(k)] = near[static_cast<std::size_t>(a * nv + b)] || g.coeff(k, k) > 0.0;
    }
  }
  return band;
}

// The control points that can move a point of the curves (numbered i * count_v + j, marked
// kAcrossU and/or kAcrossV): those whose supports meet the curves' pieces, closed intervals (a
// support that ends on a curve holds too, which keeps the cross derivative there as well). Each
// piece is halved until its control box reaches at most kNarrow more points than a span's in u
// or in v (an iso-line's box is exact at once), or kDeepest halvings, and held whole then.
std::vector<char> held_points(const NurbsSurface& s, const std::vector<geom::NurbsCurve2>& curves) {
  constexpr int kNarrow = 2;
  constexpr int kDeepest = 12;  // a piece 4096 times shorter: boxes that tight hold no more than needed
  const int cv = s.count_v();
  std::vector<char> held(static_cast<std::size_t>(s.count_u()) * cv, 0);
  // Indices of the control points whose supports meet [a, b] along one direction.
  auto reach = [](const std::vector<double>& knots, int degree, int count, double a, double b) {
    int first = count, last = -1;
    for (int i = 0; i < count; ++i) {
      if (knots[static_cast<std::size_t>(i)] <= b && knots[static_cast<std::size_t>(i + degree + 1)] >= a) {
        first = std::min(first, i);
        last = i;
      }
    }
    return std::pair{first, last};
  };
  auto hold = [&](const geom::NurbsCurve2& piece, int depth, auto&& self) -> void {
    const geom::Box2 box = geom::control_box(piece);
    const auto [u0, u1] = reach(s.knots_u(), s.degree_u(), s.count_u(), box.min.x(), box.max.x());
    const auto [v0, v1] = reach(s.knots_v(), s.degree_v(), s.count_v(), box.min.y(), box.max.y());
    const bool narrow_u = u1 - u0 <= s.degree_u() + kNarrow, narrow_v = v1 - v0 <= s.degree_v() + kNarrow;
    if (!narrow_u && !narrow_v && depth < kDeepest) {
      const auto [a, b] = geom::split(piece, 0.5 * (piece.first_param() + piece.last_param()));
      self(a, depth + 1, self);
      self(b, depth + 1, self);
      return;
    }
    const char why = static_cast<char>((narrow_u || !narrow_v ? kAcrossU : 0) | (narrow_v || !narrow_u ? kAcrossV : 0));
    for (int i = u0; i <= u1; ++i) {
      for (int j = v0; j <= v1; ++j) held[static_cast<std::size_t>(i * cv + j)] |= why;
    }
  };
  for (const geom::NurbsCurve2& c : curves) {
    for (const geom::NurbsCurve2& piece : geom::bezier_segments(c)) hold(piece, 0, hold);
  }
  return held;
}

// Of the unknowns x = M r (columns of `map`), those free to move: they move a point of the band
// and none that is held.
std::vector<char> free_unknowns(const Eigen::SparseMatrix<double>& map, const std::vector<char>& band,
                                const std::vector<char>& held) {
  std::vector<char> out(static_cast<std::size_t>(map.cols()), 0);
  for (int c = 0; c < map.outerSize(); ++c) {
    bool in_band = false, holds = false;
    for (Eigen::SparseMatrix<double>::InnerIterator it(map, c); it; ++it) {
      in_band |= band[static_cast<std::size_t>(it.row())] != 0;
      holds |= held[static_cast<std::size_t>(it.row())] != 0;
    }
    out[static_cast<std::size_t>(c)] = in_band && !holds;
  }
  return out;
}

// The largest distance between two surfaces along the curves, at kSteps + 1 points of every
// Bezier piece.
double distance_along(const NurbsSurface& a, const NurbsSurface& b, const std::vector<geom::NurbsCurve2>& curves) {
  constexpr int kSteps = 32;
  double m = 0.0;
  for (const geom::NurbsCurve2& c : curves) {
    for (const geom::NurbsCurve2& piece : geom::bezier_segments(c)) {
      for (int k = 0; k <= kSteps; ++k) {
        const Vec2 uv = clamped(a, piece.evaluate(piece.first_param() + (piece.last_param() - piece.first_param()) * k / kSteps));
        m = std::max(m, (a.evaluate(uv.x(), uv.y()) - b.evaluate(uv.x(), uv.y())).norm());
      }
    }
  }
  return m;
}

// The system (A + mu G) d = r over displacements, over the free unknowns only (the others held
// at zero), built in one pass over the columns. G may be empty (A is then the whole matrix).
struct Confined {
  Eigen::SparseMatrix<double> k;
  Eigen::MatrixXd r;
  std::vector<int> unknowns;  // the free ones, ascending: row x of k and r is unknown unknowns[x]

  // The displacements of all n unknowns, given those of the free ones.
  Eigen::MatrixXd expanded(Eigen::Index n, const Eigen::MatrixXd& d) const {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, d.cols());
    for (std::size_t x = 0; x < unknowns.size(); ++x) out.row(unknowns[x]) = d.row(static_cast<Eigen::Index>(x));
    return out;
  }
};
Confined confined(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& g, double mu, const Eigen::MatrixXd& r,
                  const std::vector<char>& free) {
  using Iterator = Eigen::SparseMatrix<double>::InnerIterator;
  const bool with_g = g.nonZeros() > 0;
  Confined out;
  std::vector<int> place(free.size(), -1);
  for (std::size_t c = 0; c < free.size(); ++c) {
    if (!free[c]) continue;
    place[c] = static_cast<int>(out.unknowns.size());
    out.unknowns.push_back(static_cast<int>(c));
  }
  const Eigen::Index n = static_cast<Eigen::Index>(out.unknowns.size());
  out.k.resize(n, n);
  out.r.resize(n, r.cols());
  for (Eigen::Index x = 0; x < n; ++x) out.r.row(x) = r.row(out.unknowns[static_cast<std::size_t>(x)]);
  for (Eigen::Index x = 0; x < n; ++x) {
    const int c = out.unknowns[static_cast<std::size_t>(x)];
    out.k.startVec(x);
    // Both columns' rows ascend: merged.
    Iterator p(a, c);
    std::optional<Iterator> q;
    if (with_g) q.emplace(g, c);
    while (p || (q && *q)) {
      const Eigen::Index row = !p ? q->row() : (!(q && *q) ? p.row() : std::min(p.row(), q->row()));
      double value = 0.0;
      if (p && p.row() == row) {
        value += p.value();
        ++p;
      }
      if (q && *q && q->row() == row) {
        value += mu * q->value();
        ++*q;
      }
      const int y = place[static_cast<std::size_t>(row)];
      if (y >= 0) out.k.insertBack(y, x) = value;
    }
  }
  out.k.finalize();
  return out;
}

// The displacements the surface may take, x - x0 = M d: on an unrolled surface those that keep
// it one closed face (unrolled_map), else with the control points at knots of full multiplicity
// following their neighbours (knot_continuity_map), so that the surface stays as smooth there
// as it was; `net_rows` x `net_columns` the net of d for the block solve (0: none, a sparse
// solve). The identity, `identity`, on most faces.
struct Displacements {
  Eigen::SparseMatrix<double> map;
  bool identity = false;
  int net_rows = 0, net_columns = 0;
};

Displacements displacements(const NurbsSurface& s, bool unrolled) {
  if (unrolled) return {.map = unrolled_map(s)};
  KnotContinuityMap m = knot_continuity_map(s);
  const bool identity = m.empty();
  return {.map = std::move(m.map), .identity = identity, .net_rows = m.rows, .net_columns = m.columns};
}

// The control points whose columns of the energy the solve reads: those the free unknowns move
// and those the curve's conditions reach (for the penalty's weighing).
std::vector<char> energy_columns(const Displacements& d, const std::vector<char>& free, const Eigen::SparseMatrix<double>& g) {
  std::vector<char> out(static_cast<std::size_t>(d.map.rows()), 0);
  for (int c = 0; c < d.map.outerSize(); ++c) {
    if (!free[static_cast<std::size_t>(c)]) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(d.map, c); it; ++it) out[static_cast<std::size_t>(it.row())] = 1;
  }
  for (int k = 0; k < g.outerSize(); ++k) {
    if (g.coeff(k, k) > 0.0) out[static_cast<std::size_t>(k)] = 1;
  }
  return out;
}

// The minimum over the free unknowns, as displacements from x0 added to it.
Eigen::MatrixXd confined_minimum(const Displacements& d, const Eigen::SparseMatrix<double>& a, const Gram& g, double mu,
                                 const Eigen::MatrixXd& r, const Eigen::MatrixXd& x0, const std::vector<char>& free) {
  if (d.identity) {
    const Confined c = confined(a, g.g, mu, r, free);
    return x0 + c.expanded(a.rows(), net_minimum(d.net_rows, d.net_columns, c.unknowns, c.k, c.r));
  }
  const Eigen::SparseMatrix<double> mt = d.map.transpose();
  const Eigen::SparseMatrix<double> k = a + mu * g.g;
  const Confined c = confined(mt * k * d.map, {}, 0.0, mt * r, free);
  const Eigen::MatrixXd moved = d.net_rows > 0 ? net_minimum(d.net_rows, d.net_columns, c.unknowns, c.k, c.r) : free_minimum(c.k, c.r);
  return x0 + d.map * c.expanded(d.map.cols(), moved);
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

// The largest gap at the samples when every one is within the tolerance; nothing at the first
// that is not.
std::optional<double> gap_within(const NurbsSurface& s, const std::vector<CurveSample>& samples, double tolerance) {
  double largest = 0.0;
  for (const CurveSample& c : samples) {
    largest = std::max(largest, (s.evaluate(c.uv.x(), c.uv.y()) - c.point).norm());
    if (largest > tolerance) return std::nullopt;
  }
  return largest;
}

}  // namespace

DeformedBase deform_to_contain(const NurbsSurface& surface, const geom::NurbsCurve3& curve,
                               const geom::NurbsCurve2& domain_curve, const DeformationOptions& options) {
  const std::vector<CurveSample> checks = gap_samples(surface, curve, domain_curve, options.samples_per_span);
  // A curve already on the face (on a plane, the curve through points of it stays in it) leaves
  // the face as it is.
  if (const std::optional<double> gap = gap_within(surface, checks, options.tolerance)) {
    return {.surface = surface, .gap = *gap};
  }
  NurbsSurface refined = presized(surface, domain_curve, options.period_u);
  // The band's spans are the presized net's: the curve's own scale, whatever the face's knots
  // (a face of one Bezier patch would otherwise move all over, one of many spans hardly at all).
  const NurbsSurface coarse = refined;
  DeformedBase out{.surface = surface};
  const CurveQuadrature integrals(surface, curve, domain_curve);
  for (int round = 0;; ++round) {
    const std::vector<CurveSample> quadrature = integrals.samples(refined);
    const Gram g = gram_conditions(refined, quadrature);
    const std::vector<char> band = band_around(coarse, refined, quadrature, g.g, options.margin);
    const std::vector<char> held = held_points(refined, options.held);
    const Displacements d = displacements(refined, options.period_u > 0.0);
    const std::vector<char> free = free_unknowns(d.map, band, held);
    const std::vector<char> columns = energy_columns(d, free, g.g);
    const Eigen::SparseMatrix<double> a = thin_plate_matrix(refined, options.weights, &columns);
    const Eigen::MatrixXd x0 = control_points(refined);
    const double mu = penalty(a, g.g);
    // The right-hand side over displacements from x0: K (x - x0) = mu (m - G x0).
    const Eigen::MatrixXd r = mu * (g.moments - g.g * x0);
    const Eigen::MatrixXd x = confined_minimum(d, a, g, mu, r, x0, free);
    out.surface = with_points(refined, x);
    out.refinements = round;
    const Gap gap = measure_gap(out.surface, checks, options.tolerance, held);
    out.gap = gap.largest;
    if (gap.largest <= options.tolerance || round >= options.max_refinements) {
      out.energy = thin_plate_energy(a, x - x0);
      break;
    }
    refined = refined_at(refined, gap.refine_u, gap.refine_v, options.period_u);
  }
  out.displacement = largest_displacement(surface, out.surface);
  out.held_displacement = distance_along(surface, out.surface, options.held);
  return out;
}

}  // namespace brep::connect
