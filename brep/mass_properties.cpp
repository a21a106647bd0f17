#include "brep/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geom/bounds.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_vector.hpp"
#include "geom/splitting.hpp"

namespace brep {

using geom::Vec2;
using geom::Vec3;

namespace {

// f(u, v) has `count` components; integrand callbacks write them into out[].
using Integrand = std::function<void(const geom::SurfaceD1&, double*)>;

// Breakpoints of [a, b]: the ends and the knots strictly between them.
std::vector<double> cuts(const std::vector<double>& knots, int degree, double a, double b) {
  std::vector<double> out{std::min(a, b)};
  for (double k : geom::interior_breaks(knots, degree)) {
    if (k > out.front() && k < std::max(a, b)) out.push_back(k);
  }
  out.push_back(std::max(a, b));
  return out;
}

// Bisections that place a fold (to 2^-44 of its span: the kink then left inside a piece is
// far below any quadrature tolerance).
constexpr int kFoldBisections = 44;

Vec3 normal_at(const geom::NurbsSurface& s, double u, double v) {
  const geom::SurfaceD1 d = s.evaluate_d1(u, v);
  return d.du.cross(d.dv);
}

// Where the surface folds over along u between a and b at this v (Sv vanishes and the normal
// turns over: step/linkrods.step's faces 25 and 26 do, inside their domains), |Su x Sv| has a
// kink that adaptive quadrature can only bisect towards, and it did at every outer node (face
// 25's area: 25830 outer nodes of 500 evaluations each). Normals at a and b that point apart
// mark one fold (on a surface known to fold: a span may also turn its normal that far);
// bisection on n(u) . n(a) places it.
std::optional<double> fold(const geom::NurbsSurface& s, double v, double a, double b, const Vec3& na, const Vec3& nb) {
  if (!(na.dot(nb) < 0.0)) return std::nullopt;
  for (int i = 0; i < kFoldBisections; ++i) {
    const double m = 0.5 * (a + b);
    (normal_at(s, m, v).dot(na) < 0.0 ? b : a) = m;
  }
  return 0.5 * (a + b);
}

// Samples per knot span and direction of the fold test below: neighbours then lie a quarter
// span apart, across which no unfolded patch turns its normal by a right angle.
constexpr int kFoldSamples = 4;

// Whether the surface may fold: neighbouring normals of a grid (kFoldSamples per span) that
// point apart. Only such surfaces pay for the search for folds in every inner integral.
bool may_fold(const geom::NurbsSurface& s) {
  const auto grid = [](const std::vector<double>& c) {
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
      for (int k = 0; k < kFoldSamples; ++k) out.push_back(c[i] + (c[i + 1] - c[i]) * k / kFoldSamples);
    }
    out.push_back(c.back());
    return out;
  };
  const std::vector<double> us = grid(cuts(s.knots_u(), s.degree_u(), s.first_u(), s.last_u()));
  const std::vector<double> vs = grid(cuts(s.knots_v(), s.degree_v(), s.first_v(), s.last_v()));
  std::vector<Vec3> below;
  for (const double v : vs) {
    std::vector<Vec3> row;
    for (const double u : us) row.push_back(normal_at(s, u, v));
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0 && row[i].dot(row[i - 1]) < 0.0) return true;
      if (!below.empty() && row[i].dot(below[i]) < 0.0) return true;
    }
    below = std::move(row);
  }
  return false;
}

// F(u, v) = int_{u0}^{u} f(s, v) ds, span by span; with `folds`, cut where the surface folds.
void inner(const geom::NurbsSurface& s, const Integrand& f, int count, double u0, double u, double v, bool folds,
           double* out, const geom::QuadratureOptions& options) {
  std::fill(out, out + count, 0.0);
  if (u == u0) return;
  const double sign = u < u0 ? -1.0 : 1.0;
  const std::vector<double> spans = cuts(s.knots_u(), s.degree_u(), u0, u);
  std::vector<double> c = spans;
  if (folds) {
    c.resize(1);
    Vec3 previous = normal_at(s, spans.front(), v);
    for (std::size_t i = 1; i < spans.size(); ++i) {
      const Vec3 n = normal_at(s, spans[i], v);
      if (const std::optional<double> at = fold(s, v, spans[i - 1], spans[i], previous, n)) c.push_back(*at);
      c.push_back(spans[i]);
      previous = n;
    }
  }
  double piece[16];
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    geom::integrate([&](double x, double* y) { f(s.evaluate_d1(x, v), y); }, count, c[i], c[i + 1], piece, options);
    for (int k = 0; k < count; ++k) out[k] += sign * piece[k];
  }
}

// Where the trim curve crosses the surface's knot lines (and its own knots), as parameters of
// the curve: F has kinks there (f is piecewise in v, F's u-dependence piecewise in u), so the
// outer quadrature cuts at them and sees smooth pieces only.
std::vector<double> outer_cuts(const geom::NurbsCurve2& c, const geom::NurbsSurface& s) {
  std::vector<double> out{c.first_param()};
  for (double k : geom::interior_breaks(c.knots(), c.degree())) out.push_back(k);
  const double t_tol = 1e-12 * (c.last_param() - c.first_param());
  for (int axis = 0; axis < 2; ++axis) {
    const geom::Direction d = axis == 0 ? geom::Direction::kU : geom::Direction::kV;
    for (double k : geom::interior_breaks(s.knots(d), s.degree(d))) {
      for (double t : geom::coordinate_crossings(c, axis, k, t_tol)) out.push_back(t);
    }
  }
  out.push_back(c.last_param());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// A rough integral of the largest |f| component over `box` of the parameter rectangle (a 4 x 4
// Gauss rule per span pair): the scale for absolute error bounds.
double domain_magnitude(const geom::NurbsSurface& s, const Integrand& f, int count, const geom::Box2& box) {
  const std::vector<double> cu = cuts(s.knots_u(), s.degree_u(), box.min.x(), box.max.x());
  const std::vector<double> cv = cuts(s.knots_v(), s.degree_v(), box.min.y(), box.max.y());
  const geom::QuadratureRule rule = geom::gauss_legendre(4);
  double total = 0.0;
  double y[16];
  for (std::size_t i = 0; i + 1 < cu.size(); ++i) {
    for (std::size_t j = 0; j + 1 < cv.size(); ++j) {
      const double du = cu[i + 1] - cu[i], dv = cv[j + 1] - cv[j];
      for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
        for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
          f(s.evaluate_d1(cu[i] + du * rule.nodes[a], cv[j] + dv * rule.nodes[b]), y);
          double largest = 0.0;
          for (int k = 0; k < count; ++k) largest = std::max(largest, std::abs(y[k]));
          total += rule.weights[a] * rule.weights[b] * du * dv * largest;
        }
      }
    }
  }
  return total;
}

// A trim segment whose v varies in all by less than this fraction of the domain's v range adds
// at most about that fraction of the patch's integral: |int F dv| <= max |F| TV(v), and F is
// bounded by the integral of |f| across the domain.
constexpr double kFlatSegment = 1e-10;

// Evaluations of the integrand one region integral may spend per span pair of its surface
// before its inner integrals stop bisecting: twice the most any of OCCT's sample files needs
// (Top.brep: 5e5; most need under 1.3e5).
constexpr long kEvaluationsPerSpanPair = 1'000'000;

// A bound on the total variation of v along the curve: its control polygon's (B-splines
// diminish variation).
double v_variation(const geom::NurbsCurve2& c) {
  double sum = 0.0;
  for (int i = 0; i + 1 < c.size(); ++i) sum += std::abs(c.control_point(i + 1).y() - c.control_point(i).y());
  return sum;
}

// The curve moved by -offset: dv/dt of control points far from the domain's origin loses digits
// to cancellation, and a segment along which v hardly changes is then all rounding noise that no
// quadrature converges on (occ/Top.brep written to STEP and read back: a degree-9 trim 5e-10
// tall took 29000 outer nodes, 15 s, for one face's area); near the origin it stays smooth.
geom::NurbsCurve2 moved_by(const geom::NurbsCurve2& c, const Vec2& offset) {
  std::vector<geom::NurbsCurve2::HPoint> net = c.homogeneous_points();
  for (geom::NurbsCurve2::HPoint& h : net) h.head<2>() -= h[2] * offset;
  return geom::NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(net));
}

// int_R f du dv over the patch's trimmed region, by Green's theorem on its loops.
void region_integral(const TrimmedPatch& patch, const Integrand& f, int count, double* out,
                     const geom::QuadratureOptions& options) {
  std::fill(out, out + count, 0.0);
  const geom::NurbsSurface& s = patch.surface;
  // The region's box in the domain. The inner integrals start at its edge, not the domain's:
  // F may start anywhere (the loops are closed), and from the domain's edge a small face of a
  // large surface would be the difference of integrals across the whole surface, its digits
  // lost to their cancellation (a shell 2e-4 across, four faces of spheres and boxes of radius
  // 1, came out at -1.3e-11 against its +5.8e-13, the wrong way out).
  geom::Box2 box;
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& seg : node.loop.segments()) box.extend(geom::control_box(seg.curve));
  }
  if (box.is_empty()) return;
  box.min = box.min.cwiseMax(Vec2(s.first_u(), s.first_v()));
  box.max = box.max.cwiseMin(Vec2(s.last_u(), s.last_v()));
  const double u0 = box.min.x();
  // Errors are judged against the size of the patch's integral over that box: a segment whose
  // own contribution is tiny (or rounding noise) must not ask for digits relative to itself.
  geom::QuadratureOptions local = options;
  local.absolute_tolerance = std::max(options.absolute_tolerance,
                                      options.relative_tolerance * domain_magnitude(s, f, count, box));
  // The inner integrals run once per outer node: their budget multiplies. Singular points of
  // the integrand (|Su x Sv| at an apex inside a face) may take one deep descent, not more.
  geom::QuadratureOptions inner_options = local;
  constexpr int kInnerBisections = 48;
  constexpr int kOuterBisections = 200;
  local.max_bisections = std::min(options.max_bisections, kOuterBisections);
  inner_options.max_bisections = std::min(options.max_bisections, kInnerBisections);
  const double flat_v = kFlatSegment * (s.last_v() - s.first_v());
  const bool folds = may_fold(s);
  // The whole integral's work, in evaluations of f, bounded by the patch's size: past it the
  // inner integrals take one rule each, no bisection (nested budgets multiply, and a near-spike
  // of a valid surface, a weight of 7e16 from fuzz/btx_reader_fuzz, took 3.6e6 evaluations per
  // span pair and 1.7 s for one face's volume).
  const auto span_pairs = static_cast<long>((geom::interior_breaks(s.knots_u(), s.degree_u()).size() + 1) *
                                            (geom::interior_breaks(s.knots_v(), s.degree_v()).size() + 1));
  const long evaluation_budget = kEvaluationsPerSpanPair * span_pairs;
  long evaluations = 0;
  const Integrand counted = [&](const geom::SurfaceD1& d, double* y) {
    ++evaluations;
    f(d, y);
  };
  geom::QuadratureOptions single_rule = inner_options;
  single_rule.max_bisections = 0;
  double piece[16];
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& seg : node.loop.segments()) {
      const geom::NurbsCurve2& c = seg.curve;
      // A segment along which v does not change adds nothing (dv = 0); imported pcurves of
      // such segments wobble by rounding, which is noise to skip, not to integrate (noise
      // never meets the tolerance: a trim of occ/Top.brep 1.3e-13 of the domain tall took
      // the whole bisection budget of its outer and inner rules, 6.7 s of one face's area).
      if (v_variation(c) <= flat_v) continue;
      const std::vector<double> t = outer_cuts(c, s);
      const Vec2 origin = c.control_point(0);
      const geom::NurbsCurve2 near = moved_by(c, origin);
      for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        geom::integrate(
            [&](double x, double* y) {
              Vec2 d[2];
              near.derivatives(x, 1, d);
              d[0] += origin;
              inner(s, counted, count, u0, d[0].x(), d[0].y(), folds, y,
                    evaluations < evaluation_budget ? inner_options : single_rule);
              for (int k = 0; k < count; ++k) y[k] *= d[1].y();
            },
            count, t[i], t[i + 1], piece, local);
        for (int k = 0; k < count; ++k) out[k] += piece[k];
      }
    }
  }
}

// The patch with `origin` moved to the origin. Derivatives of a net far from the origin lose
// digits to cancellation (a pole's vanishing Su comes out as rounding noise the quadrature
// cannot integrate away); the same net near the origin keeps them.
TrimmedPatch moved_to(const TrimmedPatch& patch, const Vec3& origin) {
  TrimmedPatch out = patch;
  std::vector<geom::Vec4> net = patch.surface.homogeneous_points();
  for (geom::Vec4& h : net) h.head<3>() -= h[3] * origin;
  const geom::NurbsSurface& s = patch.surface;
  out.surface = geom::NurbsSurface::from_homogeneous(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                                     s.count_u(), s.count_v(), std::move(net));
  return out;
}

}  // namespace

double patch_area(const TrimmedPatch& original, const geom::QuadratureOptions& options) {
  const TrimmedPatch patch = moved_to(original, geom::control_box(original.surface).center());
  double area = 0.0;
  region_integral(
      patch, [](const geom::SurfaceD1& d, double* y) { y[0] = d.du.cross(d.dv).norm(); }, 1, &area, options);
  return area;
}

MassProperties mass_properties(const Solid& solid, const geom::QuadratureOptions& options) {
  return mass_properties(std::span<const TrimmedPatch>(solid.patches()), options);
}

MassProperties mass_properties(std::span<const TrimmedPatch> patches, const geom::QuadratureOptions& options) {
  // Per patch: volume (1/3) P.n, centroid numerator (1/2) (x^2 nx, y^2 ny, z^2 nz), area |n|,
  // with n = Su x Sv turned outward. P is taken from the centre of the solid's box: the
  // integrals are translation-invariant for a closed surface, and far from the origin the
  // terms would otherwise be large and cancel.
  geom::Box3 box;
  for (const TrimmedPatch& patch : patches) box.extend(geom::control_box(patch.surface));
  const Vec3 origin = box.is_empty() ? Vec3::Zero() : box.center();
  MassProperties m;
  Vec3 moment = Vec3::Zero();
  for (const TrimmedPatch& original : patches) {
    const TrimmedPatch patch = moved_to(original, origin);
    const double sign = patch.orientation_sign();
    double sums[5];
    region_integral(
        patch,
        [sign](const geom::SurfaceD1& d, double* y) {
          const Vec3 n = sign * d.du.cross(d.dv);
          const Vec3& p = d.point;
          y[0] = p.dot(n) / 3.0;
          y[1] = 0.5 * p.x() * p.x() * n.x();
          y[2] = 0.5 * p.y() * p.y() * n.y();
          y[3] = 0.5 * p.z() * p.z() * n.z();
          y[4] = n.norm();
        },
        5, sums, options);
    m.volume += sums[0];
    moment += Vec3(sums[1], sums[2], sums[3]);
    m.area += sums[4];
  }
  m.centroid = origin + (m.volume != 0.0 ? Vec3(moment / m.volume) : Vec3::Zero());
  return m;
}

}  // namespace brep
