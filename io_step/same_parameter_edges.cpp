#include "io_step/same_parameter_edges.hpp"

#include <algorithm>

#include "geom/closest_point.hpp"
#include "geom/curve_on_surface.hpp"
#include "geom/knot_vector.hpp"
#include "geom/reparametrization.hpp"

namespace brep::io {

bool runs_like_first_use(const Solid& solid, const Edge& e, const SegmentUse& u) {
  return solid.patch(e.uses.front().patch).reversed != solid.patch(u.patch).reversed;
}

double parameter_deviation(const geom::NurbsSurface& s, const geom::NurbsCurve2& p, const geom::NurbsCurve3& c) {
  constexpr int kSamples = 64;  // as many as the export's own check takes
  const double a = c.first_param(), b = c.last_param();
  const geom::NurbsCurve2 q = geom::reparametrized(p, a, b);
  double worst = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = a + (b - a) * i / kSamples;
    const geom::Vec2 uv = q.evaluate(t);
    worst = std::max(worst, (s.evaluate(uv.x(), uv.y()) - c.evaluate(t)).norm());
  }
  return worst;
}

std::optional<geom::NurbsCurve2> line_following(const geom::NurbsSurface& s, const geom::NurbsCurve2& line,
                                                const geom::NurbsCurve3& c) {
  if (line.degree() != 1 || line.size() != 2 || line.is_rational()) return std::nullopt;
  const geom::NurbsCurve2 p = geom::reparametrized(line, c.first_param(), c.last_param());
  const std::optional<geom::NurbsCurve3> image = geom::exact_image(s, p);
  if (!image) return std::nullopt;
  const geom::CurveProjector<3> on_image(*image), on_c(c);
  // The pieces: c's spans cut where the image's knots fall on c.
  std::vector<double> t{c.first_param()};
  for (const double k : geom::interior_breaks(c.knots(), c.degree())) t.push_back(k);
  for (const double k : geom::interior_breaks(image->knots(), image->degree())) {
    t.push_back(on_c.closest_point(image->evaluate(k)).u);
  }
  t.push_back(c.last_param());
  std::sort(t.begin(), t.end());
  const double gap = 1e-9 * (c.last_param() - c.first_param());  // pieces shorter than this are one knot
  t.erase(std::unique(t.begin(), t.end(), [&](double a, double b) { return b - a <= gap; }), t.end());
  t.back() = c.last_param();
  const auto parameter_at = [&](double ti) { return on_image.closest_point(c.evaluate(ti)).u; };
  std::vector<double> at{p.first_param()};
  for (std::size_t i = 1; i + 1 < t.size(); ++i) at.push_back(parameter_at(t[i]));
  at.push_back(p.last_param());
  std::vector<geom::Vec3> points;
  double w = 1.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) {
      const double middle = parameter_at(0.5 * (t[i - 1] + t[i]));
      if (!(at[i - 1] < middle && middle < at[i])) return std::nullopt;  // not monotonic: not one arc
      w *= (middle - at[i - 1]) / (at[i] - middle);
    }
    const geom::Vec2 x = p.evaluate(at[i]);
    points.emplace_back(w * x.x(), w * x.y(), w);
  }
  std::vector<double> knots{t.front()};
  knots.insert(knots.end(), t.begin(), t.end());
  knots.push_back(t.back());
  return geom::NurbsCurve2::from_homogeneous(1, std::move(knots), std::move(points));
}

namespace {

// The use's pcurve in the edge's direction.
geom::NurbsCurve2 along_edge(const Solid& solid, const Edge& e, const SegmentUse& u) {
  const geom::NurbsCurve2& p = solid.segment(u).curve;
  return u == e.uses.front() || runs_like_first_use(solid, e, u) ? p : geom::reversed(p);
}

bool traces(const Solid& solid, const Edge& e, const geom::NurbsCurve3& c, double tolerance) {
  for (const SegmentUse& u : e.uses) {
    if (parameter_deviation(solid.patch(u.patch).surface, along_edge(solid, e, u), c) > tolerance) return false;
  }
  return true;
}

// The exact image of one of the edge's pcurves, in the edge's direction: an iso-line on a
// curved surface first (a plane's pcurve can follow any curve, a curved surface's only some),
// else any pcurve on a plane.
std::optional<geom::NurbsCurve3> exact_curve(const Solid& solid, const Edge& e) {
  for (const bool on_plane : {false, true}) {
    for (const SegmentUse& u : e.uses) {
      const geom::NurbsSurface& s = solid.patch(u.patch).surface;
      if (geom::is_affine(s, 0.0) != on_plane) continue;
      if (std::optional<geom::NurbsCurve3> c = geom::exact_image(s, along_edge(solid, e, u))) return c;
    }
  }
  return std::nullopt;
}

// The pcurve of use `u` made to trace c: its own where it does, a plane's preimage, or a
// straight pcurve reparametrised along a conic.
std::optional<geom::NurbsCurve2> tracing(const Solid& solid, const Edge& e, const SegmentUse& u,
                                         const geom::NurbsCurve3& c, double tolerance) {
  const geom::NurbsSurface& s = solid.patch(u.patch).surface;
  geom::NurbsCurve2 p = along_edge(solid, e, u);
  if (parameter_deviation(s, p, c) <= tolerance) return p;
  std::optional<geom::NurbsCurve2> q = geom::is_affine(s, 0.0) ? geom::affine_preimage(s, c) : line_following(s, p, c);
  if (!q || parameter_deviation(s, *q, c) > tolerance) return std::nullopt;
  return q;
}

// The edge with `c` as its 3D curve and every pcurve made to trace it, or nullopt.
std::optional<SameParameterEdge> traced_by_all(const Solid& solid, const Edge& e, const geom::NurbsCurve3& c,
                                               double tolerance) {
  SameParameterEdge out{c, {}};
  for (const SegmentUse& u : e.uses) {
    std::optional<geom::NurbsCurve2> p = tracing(solid, e, u, c, tolerance);
    if (!p) return std::nullopt;
    const bool forward = u == e.uses.front() || runs_like_first_use(solid, e, u);
    out.pcurves.emplace(u, forward ? std::move(*p) : geom::reversed(*p));
  }
  return out;
}

// An exact image of a pcurve as the 3D curve first, else the edge's own curve.
std::optional<SameParameterEdge> exact_edge(const Solid& solid, const Edge& e,
                                            const std::optional<geom::NurbsCurve3>& curve, double tolerance) {
  if (const std::optional<geom::NurbsCurve3> c = exact_curve(solid, e)) {
    if (std::optional<SameParameterEdge> out = traced_by_all(solid, e, *c, tolerance)) return out;
  }
  if (curve) return traced_by_all(solid, e, *curve, tolerance);
  return std::nullopt;
}

}  // namespace

std::map<int, SameParameterEdge> same_parameter_edges(const Solid& solid,
                                                      const std::vector<std::optional<geom::NurbsCurve3>>& curves,
                                                      double tolerance) {
  std::map<int, SameParameterEdge> out;
  for (int i = 0; i < static_cast<int>(solid.edges().size()); ++i) {
    const Edge& e = solid.edges()[static_cast<std::size_t>(i)];
    if (e.degenerate || e.uses.empty()) continue;
    const std::optional<geom::NurbsCurve3>& c = curves[static_cast<std::size_t>(i)];
    if (c && traces(solid, e, *c, tolerance)) continue;
    if (std::optional<SameParameterEdge> exact = exact_edge(solid, e, c, tolerance)) out.emplace(i, std::move(*exact));
  }
  return out;
}

}  // namespace brep::io
