#include "brep/user_trimming.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/circle.hpp"
#include "geom/curve_intersection.hpp"
#include "geom/interpolation.hpp"
#include "geom/splitting.hpp"

namespace brep {

namespace {

using geom::NurbsCurve2;
using geom::Vec2;

[[noreturn]] void fail(const std::string& message) { throw Error(ErrorCode::kInvalidArgument, message); }

void require_points(std::span<const Vec2> points, const char* what) {
  if (points.size() < 3) fail(fmt::format("{}: {} points; a closed curve needs at least 3", what, points.size()));
  for (const Vec2& p : points) {
    if (!p.allFinite()) fail(fmt::format("{}: a point is not finite", what));
  }
}

// Pieces short enough that one piece does not cross itself: the Bezier segments, each cut in
// four (a cubic Bezier's loop needs most of its parameter range).
std::vector<NurbsCurve2> short_pieces(const NurbsCurve2& c) {
  std::vector<NurbsCurve2> out;
  for (const NurbsCurve2& b : geom::bezier_segments(c)) {
    const double t0 = b.first_param();
    const double t1 = b.last_param();
    for (int k = 0; k < 4; ++k) out.push_back(geom::segment(b, t0 + (t1 - t0) * k / 4, t0 + (t1 - t0) * (k + 1) / 4));
  }
  return out;
}

// Whether the closed curve crosses or touches itself away from the joints of its pieces.
bool crosses_itself(const NurbsCurve2& c, double tol) {
  const std::vector<NurbsCurve2> pieces = short_pieces(c);
  const std::size_t n = pieces.size();
  const geom::CurveIntersectionOptions options{.tolerance = tol, .max_depth = 60, .max_pairs = 200000};
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const bool next = b == a + 1;
      const bool wraps = a == 0 && b == n - 1;
      const geom::CurveIntersections x = geom::intersect(pieces[a], pieces[b], options);
      if (!x.overlaps.empty()) return true;
      for (const geom::CurveCrossing& k : x.crossings) {
        const bool at_joint = (next && (k.point - pieces[a].evaluate(pieces[a].last_param())).norm() <= tol) ||
                              (wraps && (k.point - pieces[a].evaluate(pieces[a].first_param())).norm() <= tol);
        if (!at_joint) return true;
      }
    }
  }
  return false;
}

bool inside_domain(const geom::NurbsSurface& s, const NurbsCurve2& c, double tol) {
  const geom::Box2 box = TrimLoop({TrimSegment{.curve = c, .edge = {}}}).bounds();
  if (box.min.x() >= s.first_u() - tol && box.max.x() <= s.last_u() + tol && box.min.y() >= s.first_v() - tol &&
      box.max.y() <= s.last_v() + tol) {
    return true;
  }
  // The control polygon leaves the domain; the curve may not: look at the curve itself.
  const int samples = 64 * c.size();
  for (int k = 0; k <= samples; ++k) {
    const Vec2 p = c.evaluate(c.first_param() + (c.last_param() - c.first_param()) * k / samples);
    if (p.x() < s.first_u() - tol || p.x() > s.last_u() + tol || p.y() < s.first_v() - tol || p.y() > s.last_v() + tol) {
      return false;
    }
  }
  return true;
}

}  // namespace

NurbsCurve2 closed_polygon(std::span<const Vec2> points) {
  require_points(points, "closed_polygon");
  std::vector<Vec2> poles(points.begin(), points.end());
  poles.push_back(points.front());
  std::vector<double> knots{0.0, 0.0};
  for (std::size_t k = 1; k + 1 < poles.size(); ++k) knots.push_back(static_cast<double>(k));
  knots.push_back(static_cast<double>(poles.size() - 1));
  knots.push_back(static_cast<double>(poles.size() - 1));
  return NurbsCurve2(1, std::move(knots), std::move(poles));
}

NurbsCurve2 closed_spline(std::span<const Vec2> points) {
  require_points(points, "closed_spline");
  return geom::interpolate_cubic<2>(points, true);
}

NurbsCurve2 circle_curve(const Vec2& center, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !center.allFinite()) {
    fail(fmt::format("circle_curve: radius {} at ({}, {}) is not a circle", radius, center.x(), center.y()));
  }
  return geom::circle<2>(center, Vec2(1, 0), Vec2(0, 1), radius);
}

TrimmedPatch trim_surface(const geom::NurbsSurface& surface, const std::vector<UserTrimCurve>& curves, double tol) {
  if (curves.empty()) fail("trim_surface: no curves; at least one island is needed");
  std::vector<TrimLoop> loops;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const NurbsCurve2& c = curves[k].curve;
    const double gap = (c.evaluate(c.first_param()) - c.evaluate(c.last_param())).norm();
    if (gap > tol) fail(fmt::format("trim curve {} is not closed: its ends are {:.3g} apart (tolerance {:.3g})", k, gap, tol));
    TrimLoop loop({TrimSegment{.curve = c, .edge = {}}});
    const double area = loop.signed_area();
    if (std::abs(area) <= tol * tol) fail(fmt::format("trim curve {} encloses no area ({:.3g})", k, area));
    if (!inside_domain(surface, c, tol)) {
      fail(fmt::format("trim curve {} leaves the surface's domain [{}, {}] x [{}, {}]", k, surface.first_u(),
                       surface.last_u(), surface.first_v(), surface.last_v()));
    }
    if (crosses_itself(c, tol)) fail(fmt::format("trim curve {} crosses itself", k));
    const bool want_ccw = curves[k].role == TrimRole::kIsland;
    loops.push_back(loop.counter_clockwise() == want_ccw ? std::move(loop) : loop.reversed());
  }
  // from_handedness names the loops by index, the curves' own order; it rejects crossings and
  // nestings the roles contradict.
  return TrimmedPatch{.surface = surface, .region = CsgTree2D::from_handedness(std::move(loops), tol), .reversed = false};
}

Solid single_face_shell(TrimmedPatch patch, double tol) {
  std::vector<TrimmedPatch> patches;
  patches.push_back(std::move(patch));
  return link_by_geometry(std::move(patches), tol);
}

}  // namespace brep
