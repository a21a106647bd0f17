#include "boolean/cut_curves.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "base/error.hpp"
#include "boolean/repeated_curves.hpp"
#include "geom/closest_point.hpp"
#include "geom/curve_intersection.hpp"
#include "geom/joining.hpp"
#include "geom/splitting.hpp"
#include "ssi/ssi.hpp"

namespace brep::boolean {

namespace {

// Parameters where the pcurve crosses the patch's trim loops.
void trim_crossings(const geom::NurbsCurve2& pcurve, const TrimmedPatch& patch, double tol, std::vector<double>& out) {
  geom::CurveIntersectionOptions o;
  o.tolerance = parametric_tolerance(patch.surface, tol);
  for (const CsgNode& node : patch.region.nodes()) {
    for (const TrimSegment& s : node.loop.segments()) {
      const geom::CurveIntersections x = geom::intersect(pcurve, s.curve, o);
      for (const geom::CurveCrossing& c : x.crossings) out.push_back(c.ta);
      for (const geom::CurveOverlap& v : x.overlaps) {
        out.push_back(v.ta0);
        out.push_back(v.ta1);
      }
    }
  }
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
// reach would give edges that do not meet (or cut the wrong pieces): a clear error instead.
void require_fitted(const ssi::SsiBranch& br, double reach) {
  const double worst = std::max({br.curve_deviation, br.pcurve_a_deviation, br.pcurve_b_deviation});
  if (worst <= reach) return;
  const ssi::SsiPoint& p = br.points.front();
  throw Error(ErrorCode::kNotConverged,
              fmt::format("ssi: a branch of {} points from A(u, v) = ({:.9g}, {:.9g}), B(u, v) = ({:.9g}, {:.9g}) "
                          "could not be fitted within {:.3g} (its curves stray {:.3g} from the surfaces)",
                          br.points.size(), p.uv_a[0], p.uv_a[1], p.uv_b[0], p.uv_b[1], reach, worst));
}

}  // namespace

PatchCuts cut_curves(const TrimmedPatch& a, const TrimmedPatch& b, double tol, const Budget& budget) {
  PatchCuts out;
  ssi::SsiOptions options;
  options.budget = budget;
  const ssi::SsiResult r = ssi::intersect(a.surface, b.surface, options);
  out.branches = static_cast<int>(r.branches.size());
  for (const ssi::SsiBranch& br : r.branches) {
    require_fitted(br, kVertexReach * tol);
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    std::vector<double> cuts{t0, t1};
    trim_crossings(br.pcurve_a, a, tol, cuts);
    trim_crossings(br.pcurve_b, b, tol, cuts);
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
    const bool loop = br.closed && at.size() == 2;  // crosses no trim: in or out as a whole
    if (loop) at.push_back(t1);
    for (std::size_t k = 0; k + 1 < at.size() - (loop ? 1 : 0); ++k) {
      const double s0 = loop ? t0 : at[k], s1 = loop ? t1 : at[k + 1];
      const double tm = 0.5 * (s0 + s1);
      const Containment in_a = where(a, br.pcurve_a.evaluate(tm), tol);
      const Containment in_b = where(b, br.pcurve_b.evaluate(tm), tol);
      // Outside either region, or along trims of both (an edge on an edge): no new edge.
      if (in_a == Containment::kOut || in_b == Containment::kOut) continue;
      if (in_a == Containment::kOn && in_b == Containment::kOn) continue;
      CutCurve c = loop ? CutCurve{br.curve, br.pcurve_a, br.pcurve_b, true}
                        : CutCurve{geom::segment(br.curve, s0, s1), geom::segment(br.pcurve_a, s0, s1),
                                   geom::segment(br.pcurve_b, s0, s1), false};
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
