#pragma once
// Internal: curves and surfaces seen as detail::Spline, so the algorithms of spline.hpp serve
// both. A surface along direction d is a spline whose "points" are the lines of its net across
// d, each flattened into one Eigen::VectorXd of homogeneous coordinates.

#include "geom/detail/spline.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom::detail {

template <int Dim>
using CurveSpline = Spline<typename NurbsCurve<Dim>::HPoint>;
using SurfaceSpline = Spline<Eigen::VectorXd>;

template <int Dim>
CurveSpline<Dim> as_spline(const NurbsCurve<Dim>& c) {
  return {c.degree(), c.knots(), c.homogeneous_points()};
}

template <int Dim>
NurbsCurve<Dim> as_curve(CurveSpline<Dim> s) {
  return NurbsCurve<Dim>::from_homogeneous(s.degree, std::move(s.knots), std::move(s.points));
}

// The lines of a count_u x count_v net (point (i, j) at i * count_v + j) that run along d,
// each flattened into one vector of homogeneous coordinates.
inline std::vector<Eigen::VectorXd> net_lines(const std::vector<Vec4>& net, int count_u, int count_v, Direction d) {
  const bool along_u = d == Direction::kU;
  const int lines = along_u ? count_u : count_v;
  const int across = along_u ? count_v : count_u;
  std::vector<Eigen::VectorXd> out;
  out.reserve(static_cast<std::size_t>(lines));
  for (int a = 0; a < lines; ++a) {
    Eigen::VectorXd line(4 * across);
    for (int b = 0; b < across; ++b) {
      const int i = along_u ? a : b;
      const int j = along_u ? b : a;
      line.segment<4>(4 * b) = net[static_cast<std::size_t>(i * count_v + j)];
    }
    out.push_back(std::move(line));
  }
  return out;
}

// The net back from lines along d; its counts are (lines, points per line) along (d, across).
inline std::vector<Vec4> net_from_lines(const std::vector<Eigen::VectorXd>& lines, Direction d, int& count_u,
                                        int& count_v) {
  const bool along_u = d == Direction::kU;
  const int count = static_cast<int>(lines.size());
  const int across = lines.empty() ? 0 : static_cast<int>(lines[0].size() / 4);
  count_u = along_u ? count : across;
  count_v = along_u ? across : count;
  std::vector<Vec4> net(static_cast<std::size_t>(count_u * count_v));
  for (int a = 0; a < count; ++a) {
    for (int b = 0; b < across; ++b) {
      const int i = along_u ? a : b;
      const int j = along_u ? b : a;
      net[static_cast<std::size_t>(i * count_v + j)] = lines[static_cast<std::size_t>(a)].segment<4>(4 * b);
    }
  }
  return net;
}

inline SurfaceSpline as_spline(const NurbsSurface& s, Direction d) {
  return {s.degree(d), s.knots(d), net_lines(s.homogeneous_points(), s.count_u(), s.count_v(), d)};
}

// The surface whose direction d is `spline` and whose other direction is that of `like`.
inline NurbsSurface as_surface(const NurbsSurface& like, Direction d, SurfaceSpline spline) {
  int cu = 0, cv = 0;
  std::vector<Vec4> net = net_from_lines(spline.points, d, cu, cv);
  // Knot insertion mixes weights as alpha w + (1 - alpha) w, which rounds: a polynomial
  // surface's pieces would get weights of 1 - 1e-16 and count as rational.
  if (!like.is_rational()) {
    for (Vec4& h : net) h = Vec4(h[0] / h[3], h[1] / h[3], h[2] / h[3], 1.0);
  }
  if (d == Direction::kU) {
    return NurbsSurface::from_homogeneous(spline.degree, like.degree_v(), std::move(spline.knots), like.knots_v(),
                                          cu, cv, std::move(net));
  }
  return NurbsSurface::from_homogeneous(like.degree_u(), spline.degree, like.knots_u(), std::move(spline.knots),
                                        cu, cv, std::move(net));
}

}  // namespace brep::geom::detail
