#include "brep/mass_properties.hpp"

#include <algorithm>
#include <cmath>

#include "geom/bounds.hpp"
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

// F(u, v) = int_{u0}^{u} f(s, v) ds, span by span.
void inner(const geom::NurbsSurface& s, const Integrand& f, int count, double u, double v, double* out,
           const geom::QuadratureOptions& options) {
  std::fill(out, out + count, 0.0);
  const std::vector<double> c = cuts(s.knots_u(), s.degree_u(), s.first_u(), u);
  double piece[16];
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    geom::integrate([&](double x, double* y) { f(s.evaluate_d1(x, v), y); }, count, c[i], c[i + 1], piece, options);
    for (int k = 0; k < count; ++k) out[k] += piece[k];
  }
}

// The v-parameters where the degree-1 segment c crosses the surface's v-knot lines, as
// parameters of c: F has a kink there, so the outer quadrature cuts at them. Curved trims
// are left to the adaptive quadrature.
std::vector<double> outer_cuts(const geom::NurbsCurve2& c, const geom::NurbsSurface& s) {
  std::vector<double> out{c.first_param()};
  for (double k : geom::interior_breaks(c.knots(), c.degree())) out.push_back(k);
  if (c.degree() == 1) {
    for (std::size_t i = 0; i + 1 < static_cast<std::size_t>(c.size()); ++i) {
      const Vec2 p = c.control_point(static_cast<int>(i));
      const Vec2 q = c.control_point(static_cast<int>(i) + 1);
      const double t0 = c.knots()[i + 1];
      const double t1 = c.knots()[i + 2];
      if (p.y() == q.y()) continue;
      for (double kv : geom::interior_breaks(s.knots_v(), s.degree_v())) {
        const double a = (kv - p.y()) / (q.y() - p.y());
        if (a > 0.0 && a < 1.0) out.push_back(t0 + a * (t1 - t0));
      }
    }
  }
  out.push_back(c.last_param());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// int_R f du dv over the patch's trimmed region, by Green's theorem on its loops.
void region_integral(const TrimmedPatch& patch, const Integrand& f, int count, double* out,
                     const geom::QuadratureOptions& options) {
  std::fill(out, out + count, 0.0);
  const geom::NurbsSurface& s = patch.surface;
  double piece[16];
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& seg : node.loop.segments()) {
      const geom::NurbsCurve2& c = seg.curve;
      // A segment along which v does not change adds nothing (dv = 0).
      bool v_constant = true;
      for (int i = 1; i < c.size(); ++i) v_constant &= c.control_point(i).y() == c.control_point(0).y();
      if (v_constant) continue;
      const std::vector<double> t = outer_cuts(c, s);
      for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        geom::integrate(
            [&](double x, double* y) {
              Vec2 d[2];
              c.derivatives(x, 1, d);
              inner(s, f, count, d[0].x(), d[0].y(), y, options);
              for (int k = 0; k < count; ++k) y[k] *= d[1].y();
            },
            count, t[i], t[i + 1], piece, options);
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
  // Per patch: volume (1/3) P.n, centroid numerator (1/2) (x^2 nx, y^2 ny, z^2 nz), area |n|,
  // with n = Su x Sv turned outward. P is taken from the centre of the solid's box: the
  // integrals are translation-invariant for a closed surface, and far from the origin the
  // terms would otherwise be large and cancel.
  geom::Box3 box;
  for (const TrimmedPatch& patch : solid.patches()) box.extend(geom::control_box(patch.surface));
  const Vec3 origin = box.is_empty() ? Vec3::Zero() : box.center();
  MassProperties m;
  Vec3 moment = Vec3::Zero();
  for (const TrimmedPatch& original : solid.patches()) {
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
