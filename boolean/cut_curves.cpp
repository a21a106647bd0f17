#include "boolean/cut_curves.hpp"

#include <algorithm>

#include "geom/curve_intersection.hpp"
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

bool inside(const TrimmedPatch& patch, const geom::Vec2& uv, double tol) {
  return patch.region.classify(uv, parametric_tolerance(patch.surface, tol)) == Containment::kIn;
}

}  // namespace

PatchCuts cut_curves(const TrimmedPatch& a, const TrimmedPatch& b, double tol) {
  PatchCuts out;
  const ssi::SsiResult r = ssi::intersect(a.surface, b.surface);
  out.branches = static_cast<int>(r.branches.size());
  for (const ssi::SsiBranch& br : r.branches) {
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    std::vector<double> cuts{t0, t1};
    trim_crossings(br.pcurve_a, a, tol, cuts);
    trim_crossings(br.pcurve_b, b, tol, cuts);
    std::sort(cuts.begin(), cuts.end());
    const double min_gap = 1e-9 * (t1 - t0);
    std::vector<double> at;
    for (double t : cuts) {
      if (t < t0 || t > t1) continue;
      if (at.empty() || t - at.back() > min_gap) at.push_back(t);
    }
    if (br.closed && at.size() == 2) {
      // A loop that crosses no trim: inside both regions or not at all.
      const double tm = 0.5 * (t0 + t1);
      if (inside(a, br.pcurve_a.evaluate(tm), tol) && inside(b, br.pcurve_b.evaluate(tm), tol)) {
        out.cuts.push_back({br.curve, br.pcurve_a, br.pcurve_b, true});
      }
      continue;
    }
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
      const double s0 = at[k], s1 = at[k + 1];
      const double tm = 0.5 * (s0 + s1);
      if (!inside(a, br.pcurve_a.evaluate(tm), tol) || !inside(b, br.pcurve_b.evaluate(tm), tol)) continue;
      out.cuts.push_back({geom::segment(br.curve, s0, s1), geom::segment(br.pcurve_a, s0, s1),
                          geom::segment(br.pcurve_b, s0, s1), false});
    }
  }
  return out;
}

}  // namespace brep::boolean
