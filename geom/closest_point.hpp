#pragma once
// Point inversion: the closest point of a curve or surface to a given point. Every local
// minimum of the distance is looked for, not only the one nearest a single start: the entity
// is cut into Bezier pieces, pieces are subdivided until each is nearly flat, pieces whose box
// is farther than the best distance so far are pruned, and Newton runs from every piece left.

#include <vector>

#include "geom/bezier_polygon.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

struct ProjectionOptions {
  // Newton stops when a step moves the point less than this fraction of the entity's size.
  double relative_tolerance = 1e-13;
  int max_newton_iterations = 60;
  // Nested subdivisions of one Bezier piece (bounds the work).
  int max_depth = 12;
};

template <int Dim>
struct CurveProjection {
  double u = 0.0;
  typename NurbsCurve<Dim>::Point point;
  double distance = 0.0;
};

struct SurfaceProjection {
  double u = 0.0;
  double v = 0.0;
  Vec3 point;
  double distance = 0.0;
};

// One curve's Bezier pieces, made once for many projections onto it (the functions below
// make them on every call: most of the cost where a curve has many spans).
template <int Dim>
class CurveProjector {
 public:
  using Point = typename NurbsCurve<Dim>::Point;
  explicit CurveProjector(const NurbsCurve<Dim>& c, const ProjectionOptions& options = {});
  // As local_minima and closest_point below.
  std::vector<CurveProjection<Dim>> local_minima(const Point& p) const;
  CurveProjection<Dim> closest_point(const Point& p) const { return local_minima(p).front(); }
  // Whether some point of the curve is nearer to p than radius (a search that stops there).
  bool within(const Point& p, double radius) const;

 private:
  NurbsCurve<Dim> curve_;
  ProjectionOptions options_;
  std::vector<BezierPolygon<Dim>> pieces_;
};

extern template class CurveProjector<2>;
extern template class CurveProjector<3>;

template <int Dim>
CurveProjection<Dim> closest_point(const NurbsCurve<Dim>& c, const typename NurbsCurve<Dim>::Point& p,
                                   const ProjectionOptions& options = {});
// The local minima of the distance (interior ones and those at the ends) that could be the
// nearest, nearest first: pieces farther than the best distance found are pruned.
template <int Dim>
std::vector<CurveProjection<Dim>> local_minima(const NurbsCurve<Dim>& c, const typename NurbsCurve<Dim>::Point& p,
                                               const ProjectionOptions& options = {});

SurfaceProjection closest_point(const NurbsSurface& s, const Vec3& p, const ProjectionOptions& options = {});
// As for curves; minima at the domain's edges included.
std::vector<SurfaceProjection> local_minima(const NurbsSurface& s, const Vec3& p,
                                            const ProjectionOptions& options = {});

}  // namespace brep::geom
