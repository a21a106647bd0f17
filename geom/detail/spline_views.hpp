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

inline SurfaceSpline as_spline(const NurbsSurface& s, Direction d) {
  const bool along_u = d == Direction::kU;
  const int lines = along_u ? s.count_u() : s.count_v();
  const int across = along_u ? s.count_v() : s.count_u();
  SurfaceSpline out{s.degree(d), s.knots(d), {}};
  out.points.reserve(static_cast<std::size_t>(lines));
  for (int a = 0; a < lines; ++a) {
    Eigen::VectorXd line(4 * across);
    for (int b = 0; b < across; ++b) {
      line.segment<4>(4 * b) = along_u ? s.homogeneous_point(a, b) : s.homogeneous_point(b, a);
    }
    out.points.push_back(std::move(line));
  }
  return out;
}

// The surface whose direction d is `spline` and whose other direction is that of `like`.
inline NurbsSurface as_surface(const NurbsSurface& like, Direction d, SurfaceSpline spline) {
  const bool along_u = d == Direction::kU;
  const int lines = spline.size();
  const int across = along_u ? like.count_v() : like.count_u();
  const int cu = along_u ? lines : across;
  const int cv = along_u ? across : lines;
  std::vector<Vec4> net(static_cast<std::size_t>(cu * cv));
  for (int a = 0; a < lines; ++a) {
    for (int b = 0; b < across; ++b) {
      const int i = along_u ? a : b;
      const int j = along_u ? b : a;
      net[static_cast<std::size_t>(i * cv + j)] = spline.points[static_cast<std::size_t>(a)].segment<4>(4 * b);
    }
  }
  if (along_u) {
    return NurbsSurface::from_homogeneous(spline.degree, like.degree_v(), std::move(spline.knots), like.knots_v(),
                                          cu, cv, std::move(net));
  }
  return NurbsSurface::from_homogeneous(like.degree_u(), spline.degree, like.knots_u(), std::move(spline.knots),
                                        cu, cv, std::move(net));
}

}  // namespace brep::geom::detail
