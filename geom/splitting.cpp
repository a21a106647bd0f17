#include "geom/splitting.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/spline_views.hpp"

namespace brep::geom {

namespace {

void check_inside(double t, double a, double b, const char* what) {
  if (!(t > a && t < b)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: parameter {} is not strictly inside the domain [{}, {}]", what, t, a, b));
  }
}

// Knot insertion mixes weights as alpha w + (1 - alpha) w, which rounds: a polynomial input's
// pieces get weights of 1 - 1e-16 and would count as rational (slower, and inexact tests).
template <class P>
void keep_polynomial(std::vector<P>& points, int dim) {
  for (P& h : points) {
    h.head(dim) /= h[dim];
    h[dim] = 1.0;
  }
}

// A split this close (relative to the domain) to a knot is at that knot: else the piece
// between them is a span of a few ulps, whose control points coincide and which other systems
// refuse (OCCT: "Knots interval values too close").
constexpr double kKnotSnap = 1e-12;

double snapped_to_knot(const std::vector<double>& knots, double u, double first, double last) {
  const double reach = kKnotSnap * (last - first);
  for (double k : knots) {
    if (k != u && std::abs(k - u) <= reach) return k;
  }
  return u;
}

// Snapped to an interior knot only: a split at an end is no split.
double split_parameter(const std::vector<double>& knots, double u, double first, double last) {
  const double snapped = snapped_to_knot(knots, u, first, last);
  return snapped > first && snapped < last ? snapped : u;
}

}  // namespace

template <int Dim>
std::pair<NurbsCurve<Dim>, NurbsCurve<Dim>> split(const NurbsCurve<Dim>& c, double u) {
  u = split_parameter(c.knots(), u, c.first_param(), c.last_param());
  check_inside(u, c.first_param(), c.last_param(), "split (curve)");
  auto [left, right] = detail::split(detail::as_spline(c), u);
  if (!c.is_rational()) {
    keep_polynomial(left.points, Dim);
    keep_polynomial(right.points, Dim);
  }
  return {detail::as_curve<Dim>(std::move(left)), detail::as_curve<Dim>(std::move(right))};
}

template <int Dim>
NurbsCurve<Dim> segment(const NurbsCurve<Dim>& c, double a, double b) {
  if (!(a >= c.first_param() && b <= c.last_param() && a < b)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("segment (curve): [{}, {}] is not a part of the domain [{}, {}]",
                                                         a, b, c.first_param(), c.last_param()));
  }
  a = snapped_to_knot(c.knots(), a, c.first_param(), c.last_param());
  b = snapped_to_knot(c.knots(), b, c.first_param(), c.last_param());
  if (!(a < b)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("segment (curve): [{}, {}] is shorter than the knot resolution", a, b));
  }
  NurbsCurve<Dim> out = a > c.first_param() ? split(c, a).second : c;
  return b < out.last_param() ? split(out, b).first : out;
}

std::pair<NurbsSurface, NurbsSurface> split(const NurbsSurface& s, Direction d, double t) {
  const auto& k = s.knots(d);
  const int p = s.degree(d);
  t = split_parameter(k, t, k[static_cast<std::size_t>(p)], k[static_cast<std::size_t>(s.count(d))]);
  check_inside(t, k[static_cast<std::size_t>(p)], k[static_cast<std::size_t>(s.count(d))], "split (surface)");
  auto [low, high] = detail::split(detail::as_spline(s, d), t);
  return {detail::as_surface(s, d, std::move(low)), detail::as_surface(s, d, std::move(high))};
}

NurbsSurface segment(const NurbsSurface& s, Direction d, double a, double b) {
  const double first = s.knots(d)[static_cast<std::size_t>(s.degree(d))];
  const double last = s.knots(d)[static_cast<std::size_t>(s.count(d))];
  if (!(a >= first && b <= last && a < b)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("segment (surface): [{}, {}] is not a part of the domain [{}, {}]", a, b, first, last));
  }
  NurbsSurface out = a > first ? split(s, d, a).second : s;
  return b < last ? split(out, d, b).first : out;
}

template <int Dim>
std::vector<NurbsCurve<Dim>> bezier_segments(const NurbsCurve<Dim>& c) {
  std::vector<NurbsCurve<Dim>> out;
  for (auto& seg : detail::bezier_segments(detail::as_spline(c))) {
    if (!c.is_rational()) keep_polynomial(seg.points, Dim);
    out.push_back(detail::as_curve<Dim>(std::move(seg)));
  }
  return out;
}

template <int Dim>
std::vector<BezierPolygon<Dim>> bezier_polygons(const NurbsCurve<Dim>& c) {
  std::vector<BezierPolygon<Dim>> out;
  out.reserve(c.knots().size());
  detail::for_each_bezier_segment(c.degree(), c.knots(), c.homogeneous_points(),
                                  [&](double a, double b, const std::vector<typename NurbsCurve<Dim>::HPoint>& q) {
                                    out.push_back({q, a, b});
                                    if (!c.is_rational()) keep_polynomial(out.back().points, Dim);
                                  });
  return out;
}

std::vector<BezierPatch> bezier_patches(const NurbsSurface& s) {
  // Strips along u, then each strip cut along v.
  std::vector<BezierPatch> out;
  for (auto& strip_u : detail::bezier_segments(detail::as_spline(s, Direction::kU))) {
    const double u0 = strip_u.knots.front();
    const double u1 = strip_u.knots.back();
    const NurbsSurface strip = detail::as_surface(s, Direction::kU, std::move(strip_u));
    for (auto& piece : detail::bezier_segments(detail::as_spline(strip, Direction::kV))) {
      const double v0 = piece.knots.front();
      const double v1 = piece.knots.back();
      const int nu = strip.degree_u() + 1;
      const int nv = strip.degree_v() + 1;
      std::vector<Vec4> net(static_cast<std::size_t>(nu * nv));
      for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
          net[static_cast<std::size_t>(i * nv + j)] = piece.points[static_cast<std::size_t>(j)].segment<4>(4 * i);
        }
      }
      if (!s.is_rational()) keep_polynomial(net, 3);
      out.emplace_back(strip.degree_u(), strip.degree_v(), std::move(net), u0, u1, v0, v1);
    }
  }
  return out;
}

template std::pair<NurbsCurve<2>, NurbsCurve<2>> split(const NurbsCurve<2>&, double);
template std::pair<NurbsCurve<3>, NurbsCurve<3>> split(const NurbsCurve<3>&, double);
template NurbsCurve<2> segment(const NurbsCurve<2>&, double, double);
template NurbsCurve<3> segment(const NurbsCurve<3>&, double, double);
template std::vector<NurbsCurve<2>> bezier_segments(const NurbsCurve<2>&);
template std::vector<NurbsCurve<3>> bezier_segments(const NurbsCurve<3>&);
template std::vector<BezierPolygon<2>> bezier_polygons(const NurbsCurve<2>&);
template std::vector<BezierPolygon<3>> bezier_polygons(const NurbsCurve<3>&);

}  // namespace brep::geom
