#include "boolean/cut_curves.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "base/error.hpp"
#include "boolean/repeated_curves.hpp"
#include "geom/closest_point.hpp"
#include "geom/bounds.hpp"
#include "geom/coordinate_crossings.hpp"
#include "geom/curve_intersection.hpp"
#include "geom/joining.hpp"
#include "geom/splitting.hpp"
#include "ssi/meeting_point.hpp"
#include "ssi/ssi.hpp"

namespace brep::boolean {

namespace {

// How far past their domains planar faces are intersected, in tolerances: less than one, so
// that what SSI finds there is within the tolerance of the faces.
constexpr double kWidening = 0.9;
// Planes whose normals' cross product is below this are parallel (not widened).
constexpr double kParallelSine = 1e-3;
// SSI's point and fitting tolerances at most these fractions of the Boolean's tolerance.
constexpr double kPointShare = 1e-2;
constexpr double kFitShare = 1e-1;
// The shortest piece past a domain's edge that counts as running along it, in tolerances.
constexpr double kPressedEdge = 100.0;

// How far (in tolerances) the exact meeting point may lie from the pcurves' crossing: their
// fit error over the sine of a shallow angle (1e-3 and more); farther, Newton found another.
constexpr double kMeetingReach = 1e4;

// One branch against the trims of one of its patches (`first`: of A).
struct BranchOnPatch {
  const ssi::SsiBranch& branch;
  const geom::NurbsSurface& a;
  const geom::NurbsSurface& b;
  bool first;
  const TrimmedPatch& patch;
  const TrimNeighbours* across;
  // The branch was found on these surfaces (not on planes widened past their edges, whose
  // crossings with their straight trims are sound anyway).
  bool refine;
};

// The branch's parameter at the exact point where it meets the trim (the common point of A, B
// and the face across the trim, else of A, B and the trim's image), from t where the pcurves
// cross; t itself where that is not found near.
double meeting_parameter(const BranchOnPatch& on, int loop, int segment, double t, double tol) {
  if (!on.refine) return t;
  const ssi::SsiBranch& br = on.branch;
  ssi::SsiPoint near;
  near.point = br.curve.evaluate(t);
  near.uv_a = br.pcurve_a.evaluate(t);
  near.uv_b = br.pcurve_b.evaluate(t);
  const geom::NurbsSurface* across =
      on.across ? (*on.across)[static_cast<std::size_t>(loop)][static_cast<std::size_t>(segment)] : nullptr;
  const geom::NurbsCurve2& trim = on.patch.region.loop(loop).segments()[static_cast<std::size_t>(segment)].curve;
  std::optional<ssi::SsiPoint> x;
  if (across) x = ssi::meet_surface(on.a, on.b, *across, near);
  if (!x) {
    ssi::SsiPoint swapped = near;
    std::swap(swapped.uv_a, swapped.uv_b);
    x = on.first ? ssi::meet_curve_on_a(on.a, on.b, trim, near) : ssi::meet_curve_on_a(on.b, on.a, trim, swapped);
  }
  if (!x || (x->point - near.point).norm() > kMeetingReach * tol) return t;
  const geom::CurveProjection<3> foot = geom::closest_point(br.curve, x->point);
  return foot.distance <= tol ? foot.u : t;
}

// Parameters where the branch crosses the patch's trim loops. False where the branch runs
// along a trim about the tolerance apart (the curve intersection splits them until its bound):
// neither on the trim nor off it at this tolerance.
bool trim_crossings(const BranchOnPatch& on, double tol, std::vector<double>& out) {
  const geom::NurbsCurve2& pcurve = on.first ? on.branch.pcurve_a : on.branch.pcurve_b;
  geom::CurveIntersectionOptions o;
  o.tolerance = parametric_tolerance(on.patch.surface, tol);
  o.report_exhaustion = true;
  for (int l = 0; l < on.patch.region.size(); ++l) {
    const auto& segments = on.patch.region.loop(l).segments();
    for (int k = 0; k < static_cast<int>(segments.size()); ++k) {
      const geom::CurveIntersections x = geom::intersect(pcurve, segments[static_cast<std::size_t>(k)].curve, o);
      if (x.exhausted) return false;
      for (const geom::CurveCrossing& c : x.crossings) out.push_back(meeting_parameter(on, l, k, c.ta, tol));
      for (const geom::CurveOverlap& v : x.overlaps) {
        out.push_back(v.ta0);
        out.push_back(v.ta1);
      }
    }
  }
  return true;
}

Containment where(const TrimmedPatch& patch, const geom::Vec2& uv, double tol) {
  return patch.region.classify(uv, parametric_tolerance(patch.surface, tol));
}

// A closed piece that runs along one of the patch's closed trims (a seam circle) starts where
// that trim starts, so that the two are one edge end to end.
CutCurve aligned(const CutCurve& c, const TrimmedPatch& patch, const geom::NurbsCurve2& pcurve) {
  const double tm = 0.5 * (pcurve.first_param() + pcurve.last_param());
  const geom::Vec2 mid = pcurve.evaluate(tm);
  const TrimSegment* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& s : node.loop.segments()) {
      const double d = geom::closest_point(s.curve, mid).distance;
      if (d < best) {
        best = d;
        nearest = &s;
      }
    }
  }
  if (!nearest) return c;
  const geom::Vec2 start = nearest->start();
  const geom::Vec3 p = patch.surface.evaluate(start[0], start[1]);
  const double t = geom::closest_point(c.curve, p).u;
  CutCurve out = c;
  out.curve = geom::rotated(c.curve, t);
  out.on_a = geom::rotated(c.on_a, t);
  out.on_b = geom::rotated(c.on_b, t);
  return out;
}

// Cut pieces that run along another piece of the same pair are one edge found twice (SSI can
// trace a branch along a domain boundary twice, from two seeds, or twice through a pole).
void drop_repeated_cuts(std::vector<CutCurve>& cuts, double reach) {
  std::vector<const geom::NurbsCurve3*> curves;
  for (const CutCurve& c : cuts) curves.push_back(&c.curve);
  std::vector<CutCurve> kept;
  for (const std::size_t i : distinct_curves(curves, reach)) kept.push_back(std::move(cuts[i]));
  cuts = std::move(kept);
}

// A branch whose fitted curves stray from the surfaces by more than the edges' linking
// reach would give edges that do not meet (or cut the wrong pieces): what is wrong, for the
// caller to retry at a larger tolerance or report (a circle of tangent contact is traced
// only so well: a sphere inscribed in a cylinder strayed 3.8e-7 against a reach of 3e-7).
std::optional<std::string> unfitted(const ssi::SsiBranch& br, double reach) {
  const double worst = std::max({br.curve_deviation, br.pcurve_a_deviation, br.pcurve_b_deviation});
  if (worst <= reach) return std::nullopt;
  const ssi::SsiPoint& p = br.points.front();
  return fmt::format("ssi: a branch of {} points from A(u, v) = ({:.9g}, {:.9g}), B(u, v) = ({:.9g}, {:.9g}) "
                     "could not be fitted within {:.3g} (its curves stray {:.3g} from the surfaces)",
                     br.points.size(), p.uv_a[0], p.uv_a[1], p.uv_b[0], p.uv_b[1], reach, worst);
}

// A degree-1 polynomial surface (planar faces of boxes and prisms) carried `reach` further
// past each edge of its domain, by its own linear extension: faces a tolerance apart touch
// there (one box's side face ends a hair short of the other box's face), and SSI only sees
// what lies on its surfaces' domains.
// Degree-1 polynomial patches whose four sides are all real edges (a collapsed side is a
// degenerate edge, which widening would open up).
bool widens(const geom::NurbsSurface& s) {
  if (s.degree_u() != 1 || s.degree_v() != 1 || s.is_rational()) return false;
  const int nu = s.count_u(), nv = s.count_v();
  const auto side_length = [&](bool along_u, int fixed) {
    double length = 0.0;
    const int n = along_u ? nu : nv;
    for (int i = 0; i + 1 < n; ++i) {
      const geom::Vec3 p = along_u ? s.control_point(i, fixed) : s.control_point(fixed, i);
      const geom::Vec3 q = along_u ? s.control_point(i + 1, fixed) : s.control_point(fixed, i + 1);
      length += (q - p).norm();
    }
    return length;
  };
  return side_length(true, 0) > 0.0 && side_length(true, nv - 1) > 0.0 && side_length(false, 0) > 0.0 &&
         side_length(false, nu - 1) > 0.0;
}

geom::NurbsSurface widened(const geom::NurbsSurface& s, double reach) {
  if (!widens(s)) return s;
  std::vector<geom::Vec4> net = s.homogeneous_points();
  std::vector<double> ku = s.knots_u(), kv = s.knots_v();
  const int nu = s.count_u(), nv = s.count_v();
  const auto at = [&](int i, int j) -> geom::Vec4& { return net[static_cast<std::size_t>(i * nv + j)]; };
  // Each end row moves along its own direction by `reach` in 3D at the slowest row's speed.
  const auto extend = [&](bool along_u) {
    std::vector<double>& k = along_u ? ku : kv;
    const int n = along_u ? nu : nv, m = along_u ? nv : nu;
    const auto point = [&](int i, int j) -> geom::Vec4& { return along_u ? at(i, j) : at(j, i); };
    double shortest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m; ++j) {
      shortest = std::min(shortest, (point(1, j) - point(0, j)).head<3>().norm() / (k[2] - k[1]));
      shortest = std::min(shortest, (point(n - 1, j) - point(n - 2, j)).head<3>().norm() /
                                        (k[static_cast<std::size_t>(n)] - k[static_cast<std::size_t>(n - 1)]));
    }
    if (!(shortest > 0.0)) return false;
    const double d = reach / shortest;
    const double first = k[2] - k[1], last = k[static_cast<std::size_t>(n)] - k[static_cast<std::size_t>(n - 1)];
    for (int j = 0; j < m; ++j) {
      point(0, j) += (point(0, j) - point(1, j)) * (d / first);
      point(n - 1, j) += (point(n - 1, j) - point(n - 2, j)) * (d / last);
    }
    k[0] = k[1] = k[0] - d;
    k[static_cast<std::size_t>(n)] = k[static_cast<std::size_t>(n + 1)] = k.back() + d;
    return true;
  };
  if (!extend(true) || !extend(false)) return s;
  return geom::NurbsSurface::from_homogeneous(1, 1, std::move(ku), std::move(kv), nu, nv, std::move(net));
}

// Where the pcurve crosses the edges of the patch's untrimmed domain (when SSI ran on the
// widened surface, branches run on past them).
void domain_crossings(const geom::NurbsCurve2& pcurve, const geom::NurbsSurface& s, std::vector<double>& out) {
  const double t_tol = 1e-12 * (pcurve.last_param() - pcurve.first_param());
  for (double t : geom::coordinate_crossings(pcurve, 0, s.first_u(), t_tol)) out.push_back(t);
  for (double t : geom::coordinate_crossings(pcurve, 0, s.last_u(), t_tol)) out.push_back(t);
  for (double t : geom::coordinate_crossings(pcurve, 1, s.first_v(), t_tol)) out.push_back(t);
  for (double t : geom::coordinate_crossings(pcurve, 1, s.last_v(), t_tol)) out.push_back(t);
}

// A piece of a pcurve on the widened surface that lies past the untrimmed domain: nothing
// when it strays further than `reach` (in parameters) or past more than one side, else
// pressed onto that side (it runs along the face's edge, a tolerance off).
std::optional<geom::NurbsCurve2> into_domain(const geom::NurbsCurve2& c, const geom::NurbsSurface& s, double reach) {
  const geom::Box2 box = geom::control_box(c);
  const double out_u = std::max({s.first_u() - box.min.x(), box.max.x() - s.last_u(), 0.0});
  const double out_v = std::max({s.first_v() - box.min.y(), box.max.y() - s.last_v(), 0.0});
  if (out_u == 0.0 && out_v == 0.0) return c;
  // Past one side only (rounding aside): a piece past a corner would press into a point.
  const double rounding = 1e-3 * reach;
  if (std::max(out_u, out_v) > reach || (out_u > rounding && out_v > rounding)) return std::nullopt;
  std::vector<geom::Vec3> h = c.homogeneous_points();
  for (geom::Vec3& p : h) {
    p.x() = std::clamp(p.x(), s.first_u() * p.z(), s.last_u() * p.z());
    p.y() = std::clamp(p.y(), s.first_v() * p.z(), s.last_v() * p.z());
  }
  return geom::NurbsCurve2::from_homogeneous(c.degree(), c.knots(), std::move(h));
}

}  // namespace

PatchCuts cut_curves(const TrimmedPatch& a, const TrimmedPatch& b, double tol, double fit, const Budget& budget,
                     const TrimNeighbours* across_a, const TrimNeighbours* across_b) {
  PatchCuts out;
  ssi::SsiOptions options;
  options.budget = budget;
  // SSI's tolerances are fractions of the pair's size; at a large scale (spheres a thousand
  // units across) those fractions exceed the Boolean's own tolerance, and the fitted curves
  // strayed beyond the vertex reach. They are tightened to fractions of the tolerance there.
  geom::Box3 both = geom::tight_box(a.surface);
  both.extend(geom::tight_box(b.surface));
  const double size = std::max(both.diagonal(), 1e-300);
  options.point_tolerance = std::min(options.point_tolerance, kPointShare * tol / size);
  options.fit_tolerance = std::min(fit, kFitShare * tol / size);
  // Surfaces closer than the tolerance everywhere are one face (concentric spheres 1e-8 apart).
  options.coincidence_distance = tol;
  // Parallel surfaces farther apart than this are two faces: clear of the vertex reach, so the
  // edges on them stay apart too.
  options.apart_distance = kOffsetReach * tol;
  // Coincident faces are told apart by classification, not by SSI's regions.
  options.partial_regions = false;
  // Planes meet planes a tolerance short of their edges (near-coincident boxes); curved
  // surfaces keep their domains (a widened plane would graze them past its corners).
  // Parallel planes are left alone: their coincident regions must stay on the faces.
  const auto normal = [](const geom::NurbsSurface& s) {
    return s.normal(0.5 * (s.first_u() + s.last_u()), 0.5 * (s.first_v() + s.last_v()));
  };
  // Only where the domains themselves miss each other: a pair that meets keeps its cuts.
  ssi::SsiResult r = ssi::intersect(a.surface, b.surface, options);
  const bool wide = r.branches.empty() && widens(a.surface) && widens(b.surface) &&
                    normal(a.surface).cross(normal(b.surface)).norm() > kParallelSine;
  if (wide) r = ssi::intersect(widened(a.surface, kWidening * tol), widened(b.surface, kWidening * tol), options);
  out.branches = static_cast<int>(r.branches.size());
  out.ambiguous_offset = r.ambiguous_offset;
  for (const ssi::SsiBranch& br : r.branches) {
    if ((out.unfitted = unfitted(br, kVertexReach * tol))) return out;
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    std::vector<double> cuts{t0, t1};
    if (!trim_crossings({br, a.surface, b.surface, true, a, across_a, !wide}, tol, cuts) ||
        !trim_crossings({br, a.surface, b.surface, false, b, across_b, !wide}, tol, cuts)) {
      out.ambiguous_offset = tol;
      return out;
    }
    std::sort(cuts.begin(), cuts.end());
    // t is 3D chord length: crossings closer than the tolerance to each other or to an end
    // are one point (a tangent line ending on a cap circle crosses it a hair from its end),
    // and a branch shorter than that is a touching point, not an edge.
    const double reach = tol;
    if (t1 - t0 <= reach) continue;
    std::vector<double> at{t0};
    for (double t : cuts) {
      if (t - at.back() > reach && t1 - t > reach) at.push_back(t);
    }
    at.push_back(t1);
    // The edges of the untrimmed domains cut always: what lies past them is not on the faces.
    std::vector<double> edges;
    if (wide) {
      domain_crossings(br.pcurve_a, a.surface, edges);
      domain_crossings(br.pcurve_b, b.surface, edges);
    }
    for (double t : edges) {
      if (t > t0 && t < t1) at.push_back(t);
    }
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    const bool loop = br.closed && at.size() == 2;  // crosses no trim: in or out as a whole
    if (loop) at.push_back(t1);
    for (std::size_t k = 0; k + 1 < at.size() - (loop ? 1 : 0); ++k) {
      const double s0 = loop ? t0 : at[k], s1 = loop ? t1 : at[k + 1];
      if (s1 - s0 <= reach) continue;
      // Pressed onto a domain's edge only where it runs along it: a piece that merely grazes
      // past a corner (a sphere touching a box's corner) is no edge.
      const double pressable = s1 - s0 >= kPressedEdge * tol ? 1.0 : 0.0;
      const auto piece = [&](const geom::NurbsCurve2& c, const TrimmedPatch& p) -> std::optional<geom::NurbsCurve2> {
        geom::NurbsCurve2 part = loop ? c : geom::segment(c, s0, s1);
        if (!wide) return part;
        return into_domain(part, p.surface, pressable * parametric_tolerance(p.surface, tol));
      };
      std::optional<geom::NurbsCurve2> on_a = piece(br.pcurve_a, a), on_b = piece(br.pcurve_b, b);
      if (!on_a || !on_b) continue;
      const double tm = 0.5 * (s0 + s1);
      // Within the vertex reach of a trim is along it: a piece between it and a trim closer
      // than that would bound a face with no room inside (boxes a tolerance apart).
      const Containment in_a = where(a, on_a->evaluate(tm), kVertexReach * tol);
      const Containment in_b = where(b, on_b->evaluate(tm), kVertexReach * tol);
      // Outside either region, or along trims of both (an edge on an edge): no new edge.
      if (in_a == Containment::kOut || in_b == Containment::kOut) continue;
      if (in_a == Containment::kOn && in_b == Containment::kOn) continue;
      // Along a trim for no more than the vertex reach: a curve touching the trim from outside
      // (a circle grazing a cap's rim where two cylinders touch), one vertex, not an edge.
      if ((in_a == Containment::kOn || in_b == Containment::kOn) && s1 - s0 <= kVertexReach * tol) continue;
      CutCurve c{loop ? br.curve : geom::segment(br.curve, s0, s1), std::move(*on_a), std::move(*on_b), loop};
      c.along_a = in_a == Containment::kOn;
      c.along_b = in_b == Containment::kOn;
      if (loop && c.along_a) c = aligned(c, a, c.on_a);
      if (loop && c.along_b) c = aligned(c, b, c.on_b);
      out.cuts.push_back(std::move(c));
    }
  }
  drop_repeated_cuts(out.cuts, kVertexReach * tol);
  return out;
}

}  // namespace brep::boolean
