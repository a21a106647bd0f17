#pragma once
// A rational Bezier patch cut out of a NURBS surface, with the parameter rectangle it covers
// there; the unit that ssi/ and pmc/ subdivide (de Casteljau) until it is flat.

#include <utility>
#include <vector>

#include "geom/bounding_box.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::geom {

class BezierPatch {
 public:
  // points: (degree_u + 1) x (degree_v + 1) homogeneous points, row i along u at i * (degree_v + 1).
  BezierPatch(int degree_u, int degree_v, std::vector<Vec4> points, double u0, double u1, double v0, double v1);

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  const std::vector<Vec4>& homogeneous_points() const { return points_; }
  const Vec4& homogeneous_point(int i, int j) const {
    return points_[static_cast<std::size_t>(i * (degree_v_ + 1) + j)];
  }
  Vec3 control_point(int i, int j) const;
  double u0() const { return u0_; }
  double u1() const { return u1_; }
  double v0() const { return v0_; }
  double v1() const { return v1_; }

  // The point at (u, v) of the parent surface's parameters, inside this patch's rectangle.
  Vec3 evaluate(double u, double v) const;
  // The two halves at parameter t of the parent surface along d (de Casteljau, exact).
  std::pair<BezierPatch, BezierPatch> split(Direction d, double t) const;
  // Box of the Euclidean control points: it holds the patch (weights are positive).
  Box3 control_box() const;
  // Largest distance of a control point from the bilinear interpolant of the four corners
  // at the control point's place (i/p, j/q): zero exactly for a bilinear patch, and a bound
  // on how far the patch strays from its corners' bilinear patch for a polynomial patch.
  double flatness() const;
  // The same patch as a clamped NurbsSurface on its parameter rectangle.
  NurbsSurface to_nurbs() const;

 private:
  int degree_u_;
  int degree_v_;
  std::vector<Vec4> points_;
  double u0_, u1_, v0_, v1_;
};

}  // namespace brep::geom
