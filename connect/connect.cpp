#include "connect/connect.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/validity.hpp"
#include "connect/curve_fit_to_face.hpp"
#include "connect/parallel_tasks.hpp"
#include "connect/unrolled_face.hpp"
#include "geom/arc_length.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/joining.hpp"
#include "geom/line_segment.hpp"
#include "geom/splitting.hpp"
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

// Where the domain curve (on the unrolled face) crosses the seam between the copies, unless it
// does so at an end; throws brep::Error when it crosses more than once.
std::optional<double> seam_crossing(const geom::NurbsCurve2& d, const geom::NurbsSurface& face) {
  const double t0 = d.first_param(), t1 = d.last_param();
  const double end_slack = 1e-9 * (t1 - t0);
  std::vector<double> inner;
  for (double t : geom::coordinate_crossings(d, 0, face.last_u(), 1e-12 * (t1 - t0))) {
    if (t > t0 + end_slack && t < t1 - end_slack) inner.push_back(t);
  }
  if (inner.size() > 1) {
    throw Error(ErrorCode::kUnsupported,
                fmt::format("connection shell: the curve crosses the closed face's seam {} times; once is supported",
                            inner.size()));
  }
  return inner.empty() ? std::nullopt : std::optional<double>(inner.front());
}

// Of a closed face's two ends (end_paths), the one on the kept side of the curve: the nearer
// the domain's end `far_v` on average over u (each piece's mid v weighted by the u it spans).
const std::vector<geom::NurbsCurve2>* end_beyond(const std::vector<std::vector<geom::NurbsCurve2>>& ends, double far_v) {
  const std::vector<geom::NurbsCurve2>* best = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& end : ends) {
    double v = 0.0, span = 0.0;
    for (const geom::NurbsCurve2& piece : end) {
      const double du = std::abs(piece.evaluate(piece.last_param()).x() - piece.evaluate(piece.first_param()).x());
      v += du * piece.evaluate(0.5 * (piece.first_param() + piece.last_param())).y();
      span += du;
    }
    if (!(span > 0.0)) continue;
    const double distance = std::abs(v / span - far_v);
    if (distance < nearest) {
      nearest = distance;
      best = &end;
    }
  }
  return best;
}

// On a face closed in u, the loop of the strip between a curve that runs once around it (on
// the unrolled face, the kept side on its left) and the face's end on that side: the curve cut
// where it crosses the seam and both pieces moved into the face's one period, the seam's two
// sides and the end joining them. Running towards -u the kept side is below the curve (v
// decreasing), towards +u above it. The end is the face's own where its loop had two
// (`ends`, end_paths), else the domain's iso-line.
TrimLoop strip_beside(const geom::NurbsCurve2& d, const geom::NurbsSurface& face,
                      const std::vector<std::vector<geom::NurbsCurve2>>& ends) {
  const double u0 = face.first_u(), u1 = face.last_u(), period = u1 - u0;
  std::vector<geom::NurbsCurve2> path;
  auto into_period = [&](geom::NurbsCurve2 piece) {
    const Vec2 mid = piece.evaluate(0.5 * (piece.first_param() + piece.last_param()));
    const double shift = -period * std::floor((mid.x() - u0) / period);
    std::vector<Vec2> points = piece.control_points();
    for (Vec2& p : points) p.x() += shift;
    return geom::NurbsCurve2(piece.degree(), piece.knots(), std::move(points), piece.weights());
  };
  const std::optional<double> seam = seam_crossing(d, face);
  if (!seam) {
    path.push_back(into_period(d));
  } else {
    auto [before, after] = geom::split(d, *seam);
    // The part after the seam starts on it; the part before ends where that one ends.
    path.push_back(into_period(after));
    path.push_back(into_period(before));
  }
  const Vec2 start = path.front().evaluate(path.front().first_param());
  const Vec2 end = path.back().evaluate(path.back().last_param());
  const bool towards_minus_u = start.x() > end.x();
  const double far_v = towards_minus_u ? face.first_v() : face.last_v();
  // The far end from the seam side where the curve ends to the one where it starts.
  std::vector<geom::NurbsCurve2> far;
  if (const std::vector<geom::NurbsCurve2>* own = end_beyond(ends, far_v)) {
    far = *own;
    const Vec2 first = far.front().evaluate(far.front().first_param());
    if (std::abs(first.x() - end.x()) > 0.5 * period) {
      std::reverse(far.begin(), far.end());
      for (geom::NurbsCurve2& piece : far) piece = geom::reversed(piece);
    }
  } else {
    far.push_back(geom::line_segment<2>(Vec2(end.x(), far_v), Vec2(start.x(), far_v)));
  }
  const Vec2 a = far.front().evaluate(far.front().first_param()), b = far.back().evaluate(far.back().last_param());
  std::vector<TrimSegment> segments;
  for (geom::NurbsCurve2& p : path) segments.push_back({std::move(p), {}});
  // A seam side is left out where the curve meets the far end itself (no room between them).
  const double none = 1e-12 * (period + face.last_v() - face.first_v());
  if ((a - end).norm() > none) segments.push_back({geom::line_segment<2>(end, a), {}});
  // The end as one edge: its pieces (cut from the loop's segments) joined.
  for (std::size_t k = 0; k < far.size(); ++k) far[k] = geom::reparametrized(far[k], static_cast<double>(k), k + 1.0);
  segments.push_back({geom::join<2>(far, 1e-9 * period), {}});
  if ((start - b).norm() > none) segments.push_back({geom::line_segment<2>(b, start), {}});
  return TrimLoop(std::move(segments));
}

}  // namespace

double default_alignment_distance(const BaseFace& a, const BaseFace& b) {
  constexpr double kSegmentsOfTheShorter = 48.0;
  return std::min(polygon_length(a), polygon_length(b)) / kSegmentsOfTheShorter;
}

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
  const double eps = options.eps > 0.0 ? options.eps : default_alignment_distance(a, b);
  // Faces closed in u are unrolled (two copies side by side) for loops that run around them.
  const double closure = options.gap_tolerance;
  const BaseFace ua = a.period_u > 0.0 ? unrolled_face(a, closure) : a;
  const BaseFace ub = b.period_u > 0.0 ? unrolled_face(b, closure) : b;
  StepTimes times;
  auto lap = [start = std::chrono::steady_clock::now()](double& step) mutable {
    const auto now = std::chrono::steady_clock::now();
    step = std::chrono::duration<double>(now - start).count();
    start = now;
  };
  ConnectionCurves curves = connection_curves(ua, ub, {.eps = eps});
  lap(times.curves);
  const double size = connection_size(curves);
  const double tolerance = options.gap_tolerance * size;
  // Each face whose curve, fitted to it as given, misses it (or every face, as the seed has it) is
  // deformed to hold its step-1 curve, and the curve fitted again to the deformed face; the face
  // then holds the step-1 curve within the tolerance, but the fit can miss it by more (2.9e-7
  // against 2.6e-7 on the example at eps 0.5), so the deformation is tightened until the fit
  // holds too (kDeformationTightenings times at most; a gap left is reported by the quality).
  constexpr int kDeformationTightenings = 3;
  constexpr double kTightening = 0.25;
  std::optional<DeformedBase> da, db;
  std::array<std::optional<geom::NurbsCurve3>, 2> trued;
  BlendThirds thirds;  // each face's derivatives, taken in its task
  std::optional<BlendSystem> system;
  auto deform_and_true_up = [&](std::size_t k, const BaseFace& f, std::optional<DeformedBase>& out) {
    const CurveOnBase& c = curves.base[k];
    if (options.deformation == FaceDeformation::kWhereNeeded) {
      FittedCurve fit = curve_fit_to_face(c, f.surface, curves.segments);
      if (fit.gap <= tolerance) {
        out = DeformedBase{.surface = f.surface, .gap = fit.gap, .deformed = false};
        trued[k] = std::move(fit.curve);
        return;
      }
    }
    DeformationOptions o{.weights = options.weights, .tolerance = tolerance, .period_u = f.period_u, .held = f.held};
    for (int round = 0; round <= kDeformationTightenings; ++round, o.tolerance *= kTightening) {
      out = deform_to_contain(f.surface, c.curve, c.domain_curve, o);
      FittedCurve fit = curve_fit_to_face(c, out->surface, curves.segments);
      trued[k] = std::move(fit.curve);
      if (fit.gap <= tolerance) return;
    }
  };
  // A face's task: its curve fitted (the face deformed first where needed), then the face's
  // derivatives at the blends' thirds, which the optimisation's G1 conditions need.
  auto face_task = [&](std::size_t k, const BaseFace& f, std::optional<DeformedBase>& out) {
    deform_and_true_up(k, f, out);
    if (options.method == BlendMethod::kOptimized) thirds.derivatives[k] = derivatives_at_thirds(out->surface, curves.base[k], curves.segments);
  };
  // The system first: it takes longest, and on two threads the faces take turns beside it.
  run_in_parallel(
      [&] {
        if (options.method == BlendMethod::kOptimized) system.emplace(curves.segments, options.spans_v, options.weights, options.target);
      },
      [&] { face_task(0, ua, da); }, [&] { face_task(1, ub, db); });
  std::array<DeformedBase, 2> bases{std::move(*da), std::move(*db)};
  const std::array<geom::NurbsSurface, 2> surfaces{bases[0].surface, bases[1].surface};
  lap(times.fitting);
  // The blends start from the curves as aligned, then move onto the trued ones.
  BlendNet net = options.method == BlendMethod::kHermite
                     ? hermite_blends(curves, surfaces, options.tension, options.spans_v)
                     : initial_blends(curves, surfaces, options.tension, options.spans_v);
  for (std::size_t k = 0; k < 2; ++k) curves.base[k].curve = std::move(*trued[k]);
  move_onto_curves(net, curves.base[0].curve, curves.base[1].curve);
  lap(times.blends);
  double displacement = 0.0;
  int unknowns = 0, constraints = 0;
  if (options.method == BlendMethod::kOptimized) {
    OptimizedBlends o = system->optimize(net, thirds, options.tension);
    net = std::move(o.net);
    displacement = o.energy;
    unknowns = o.unknowns;
    constraints = o.constraints;
  }
  lap(times.optimisation);
  const ConnectionQuality quality = measure_connection(net, curves, surfaces, options.weights);
  lap(times.quality);
  std::string warning = guideline(curves, surfaces, options.tension);
  // A closed face deformed is the first copy of its unrolled surface.
  if (a.period_u > 0.0) bases[0].surface = first_copy(bases[0].surface);
  if (b.period_u > 0.0) bases[1].surface = first_copy(bases[1].surface);
  geom::NurbsSurface surface = net.surface();
  return Connection{.curves = std::move(curves),
                    .bases = std::move(bases),
                    .net = std::move(net),
                    .surface = std::move(surface),
                    .quality = quality,
                    .displacement_energy = displacement,
                    .unknowns = unknowns,
                    .constraints = constraints,
                    .warning = std::move(warning),
                    .times = times};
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
    const geom::NurbsSurface& surface = c.bases[static_cast<std::size_t>(k)].surface;
    loops.push_back(curve.drift == Vec2::Zero() ? TrimLoop({TrimSegment{.curve = d, .edge = {}}})
                                                : strip_beside(d, surface, end_paths(patch, loop)));
    return TrimmedPatch{.surface = c.bases[static_cast<std::size_t>(k)].surface,
                        .region = CsgTree2D::from_handedness(std::move(loops), 1e-9),
                        .reversed = patch.reversed};
  };
  patches.push_back(base(0, a_patch, a_loop));
  patches.push_back(base(1, b_patch, b_loop));
  // The connection surface's rectangle: its u sides meet where the ring closes. Its sides along
  // the curves are cut where a curve crosses a closed face's seam, as that face's loop is.
  const double m = c.net.pieces();
  auto along = [&](int k, const Vec2& from, const Vec2& to, std::vector<TrimSegment>& out) {
    const CurveOnBase& curve = c.curves.base[static_cast<std::size_t>(k)];
    std::optional<double> seam;
    if (curve.drift != Vec2::Zero()) seam = seam_crossing(curve.domain_curve, c.bases[static_cast<std::size_t>(k)].surface);
    if (!seam) {
      out.push_back({geom::line_segment<2>(from, to), {}});
      return;
    }
    const Vec2 cut(kBlendsPerSegment * *seam, from.y());
    out.push_back({geom::line_segment<2>(from, cut), {}});
    out.push_back({geom::line_segment<2>(cut, to), {}});
  };
  std::vector<TrimSegment> sides;
  along(0, Vec2(0, 0), Vec2(m, 0), sides);
  sides.push_back({geom::line_segment<2>(Vec2(m, 0), Vec2(m, 1)), {}});
  along(1, Vec2(m, 1), Vec2(0, 1), sides);
  sides.push_back({geom::line_segment<2>(Vec2(0, 1), Vec2(0, 0)), {}});
  patches.push_back(TrimmedPatch{.surface = c.surface,
                                 .region = CsgTree2D::from_handedness({TrimLoop(std::move(sides))}, 1e-9),
                                 .reversed = false});
  // The connection surface's own normal may run against the base faces': then it is flipped.
  // Closed curves link either way round (and the check then finds the orientations
  // inconsistent); curves cut at a seam link only the right way round.
  Solid shell = link_by_geometry(patches, tolerance);
  const std::vector<Defect> defects = check(shell, Tolerance{tolerance});
  if (defects.empty()) return shell;
  patches.back().reversed = !patches.back().reversed;
  Solid flipped = link_by_geometry(std::move(patches), tolerance);
  return check(flipped, Tolerance{tolerance}).size() < defects.size() ? flipped : shell;
}

}  // namespace brep::connect
