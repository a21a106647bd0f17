#include "connect/connect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/validity.hpp"
#include "connect/curve_fit_to_face.hpp"
#include "geom/arc_length.hpp"
#include "geom/line_segment.hpp"
#include "geom/reparametrization.hpp"

namespace brep::connect {

namespace {

using geom::Vec2;
using geom::Vec3;

double polygon_length(const BaseFace& f) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < f.polygon.size(); ++i) {
    l += (f.surface.evaluate(f.polygon[i + 1].x(), f.polygon[i + 1].y()) - f.surface.evaluate(f.polygon[i].x(), f.polygon[i].y())).norm();
  }
  return l;
}

// Section 7: Hs the shortest distance between the curves, D_l the largest first derivative of
// the base surface along its curve.
std::string guideline(const ConnectionCurves& c, const std::array<geom::NurbsSurface, 2>& bases, const Tension& w) {
  double hs = std::numeric_limits<double>::infinity();
  for (const Vec3& p : c.base[0].points) {
    for (const Vec3& q : c.base[1].points) hs = std::min(hs, (p - q).norm());
  }
  std::array<double, 2> d{0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    for (const Vec2& uv : c.base[static_cast<std::size_t>(k)].domain_points) {
      const geom::NurbsSurface& b = bases[static_cast<std::size_t>(k)];
      const geom::SurfaceD1 s = b.evaluate_d1(uv.x(), uv.y());
      // Derivatives in the domain scaled to [0, 1]^2, like the tangents (outward_derivative).
      d[static_cast<std::size_t>(k)] = std::max(
          {d[static_cast<std::size_t>(k)], s.du.norm() * (b.last_u() - b.first_u()), s.dv.norm() * (b.last_v() - b.first_v())});
    }
  }
  if (w.w1 * d[0] + w.w2 * d[1] <= 3 * hs) return {};
  return fmt::format("tension w1 {} and w2 {} break the shape guideline w1 D0 + w2 D1 <= 3 Hs ({:.4g} > {:.4g}): the "
                     "connection may fold; try w <= {:.3g}",
                     w.w1, w.w2, w.w1 * d[0] + w.w2 * d[1], 3 * hs, 3 * hs / (d[0] + d[1]));
}

}  // namespace

Connection connect_faces(const BaseFace& a, const BaseFace& b, const ConnectOptions& options) {
  for (double w : {options.tension.w1, options.tension.w2}) {
    if (!(w > 0.0 && w <= 1.0)) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("connection: tension {} is outside (0, 1]", w));
    }
  }
  if (options.spans_v < 1 || options.spans_v > 64) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("connection: {} spans across is outside [1, 64]", options.spans_v));
  }
  // A bad polygon gives a bad eps here; connection_curves checks the polygons before eps.
  const double eps = options.eps > 0.0 ? options.eps : std::min(polygon_length(a), polygon_length(b)) / 48;
  ConnectionCurves curves = connection_curves(a, b, {.eps = eps});
  double size = 0.0;
  for (const auto& c : curves.base) {
    for (const Vec3& p : c.points) size = std::max(size, (p - curves.base[0].centroid).norm());
  }
  const DeformationOptions deformation{.weights = options.weights, .tolerance = options.gap_tolerance * size};
  std::array<DeformedBase, 2> bases{deform_to_contain(a.surface, curves.base[0].curve, curves.base[0].domain_curve, deformation),
                                    deform_to_contain(b.surface, curves.base[1].curve, curves.base[1].domain_curve, deformation)};
  const std::array<geom::NurbsSurface, 2> surfaces{bases[0].surface, bases[1].surface};
  BlendNet net = options.method == BlendMethod::kHermite
                     ? hermite_blends(curves, surfaces, options.tension, options.spans_v)
                     : initial_blends(curves, surfaces, options.tension, options.spans_v);
  // The curves trued up to the deformed faces at the G1 points, and the blends moved onto them.
  for (std::size_t k = 0; k < 2; ++k) {
    curves.base[k].curve = curve_fit_to_face(curves.base[k], surfaces[k], curves.segments);
  }
  move_onto_curves(net, curves.base[0].curve, curves.base[1].curve);
  double displacement = 0.0;
  int unknowns = 0, constraints = 0;
  if (options.method == BlendMethod::kOptimized) {
    OptimizedBlends o = optimize_blends(net, curves, surfaces, options.tension, options.weights, options.target);
    net = std::move(o.net);
    displacement = o.energy;
    unknowns = o.unknowns;
    constraints = o.constraints;
  }
  const ConnectionQuality quality = measure_connection(net, curves, surfaces, options.weights);
  std::string warning = guideline(curves, surfaces, options.tension);
  geom::NurbsSurface surface = net.surface();
  return Connection{.curves = std::move(curves),
                    .bases = std::move(bases),
                    .net = std::move(net),
                    .surface = std::move(surface),
                    .quality = quality,
                    .displacement_energy = displacement,
                    .unknowns = unknowns,
                    .constraints = constraints,
                    .warning = std::move(warning)};
}

Solid connection_shell(const Connection& c, const TrimmedPatch& a_patch, int a_loop, const TrimmedPatch& b_patch,
                       int b_loop, double tolerance) {
  std::vector<TrimmedPatch> patches;
  // A base face: its other loops kept, the connection loop replaced by the curve's domain image
  // oriented by the handedness rule (the trimmed region on its left).
  auto base = [&](int k, const TrimmedPatch& patch, int loop) {
    const CurveOnBase& curve = c.curves.base[static_cast<std::size_t>(k)];
    std::vector<TrimLoop> loops;
    for (int l = 0; l < patch.region.size(); ++l) {
      if (l != loop) loops.push_back(patch.region.loop(l));
    }
    const geom::NurbsCurve2 d = curve.reversed ? geom::reversed(curve.domain_curve) : curve.domain_curve;
    loops.push_back(TrimLoop({TrimSegment{.curve = d, .edge = {}}}));
    return TrimmedPatch{.surface = c.bases[static_cast<std::size_t>(k)].surface,
                        .region = CsgTree2D::from_handedness(std::move(loops), 1e-9),
                        .reversed = patch.reversed};
  };
  patches.push_back(base(0, a_patch, a_loop));
  patches.push_back(base(1, b_patch, b_loop));
  // The connection surface's rectangle: its u sides meet where the ring closes.
  const double m = c.net.pieces();
  std::vector<TrimSegment> sides{{geom::line_segment<2>(Vec2(0, 0), Vec2(m, 0)), {}},
                                 {geom::line_segment<2>(Vec2(m, 0), Vec2(m, 1)), {}},
                                 {geom::line_segment<2>(Vec2(m, 1), Vec2(0, 1)), {}},
                                 {geom::line_segment<2>(Vec2(0, 1), Vec2(0, 0)), {}}};
  patches.push_back(TrimmedPatch{.surface = c.surface,
                                 .region = CsgTree2D::from_handedness({TrimLoop(std::move(sides))}, 1e-9),
                                 .reversed = false});
  Solid shell = link_by_geometry(patches, tolerance);
  // The connection surface's own normal may run against the base faces': then flip it.
  for (const Defect& d : check(shell, Tolerance{tolerance})) {
    if (d.kind == DefectKind::kInconsistentOrientation) {
      patches.back().reversed = !patches.back().reversed;
      return link_by_geometry(std::move(patches), tolerance);
    }
  }
  return shell;
}

}  // namespace brep::connect
