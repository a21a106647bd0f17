#pragma once
// Rational tensor-product B-spline surfaces, always clamped in both directions. The control
// net is count_u x count_v homogeneous points (w*x, w*y, w*z, w), stored row by row: point
// (i, j), i along u and j along v, at index i * count_v + j.

#include <vector>

#include "geom/vec.hpp"

namespace brep::geom {

// A point with its first derivatives.
struct SurfaceD1 {
  Vec3 point, du, dv;
};

// A point with its unit normal.
struct SurfacePointNormal {
  Vec3 point, normal;
};

// A point with its first and second derivatives (mixed included).
struct SurfaceD2 {
  Vec3 point, du, dv, duu, duv, dvv;
};

enum class Direction { kU, kV };

class NurbsSurface {
 public:
  // Throws brep::Error when the knots break a rule, the counts disagree, a coordinate is not
  // finite or a weight is not finite and positive. No weights: a polynomial surface.
  NurbsSurface(int degree_u, int degree_v, std::vector<double> knots_u, std::vector<double> knots_v,
               int count_u, int count_v, const std::vector<Vec3>& points,
               const std::vector<double>& weights = {});
  static NurbsSurface from_homogeneous(int degree_u, int degree_v, std::vector<double> knots_u,
                                       std::vector<double> knots_v, int count_u, int count_v,
                                       std::vector<Vec4> points);

  int degree_u() const { return degree_u_; }
  int degree_v() const { return degree_v_; }
  int degree(Direction d) const { return d == Direction::kU ? degree_u_ : degree_v_; }
  int count_u() const { return count_u_; }
  int count_v() const { return count_v_; }
  int count(Direction d) const { return d == Direction::kU ? count_u_ : count_v_; }
  const std::vector<double>& knots_u() const { return knots_u_; }
  const std::vector<double>& knots_v() const { return knots_v_; }
  const std::vector<double>& knots(Direction d) const { return d == Direction::kU ? knots_u_ : knots_v_; }
  const std::vector<Vec4>& homogeneous_points() const { return points_; }
  const Vec4& homogeneous_point(int i, int j) const {
    return points_[static_cast<std::size_t>(i * count_v_ + j)];
  }
  Vec3 control_point(int i, int j) const;
  double weight(int i, int j) const { return homogeneous_point(i, j)[3]; }
  bool is_rational() const { return rational_; }
  double first_u() const { return knots_u_[static_cast<std::size_t>(degree_u_)]; }
  double last_u() const { return knots_u_[static_cast<std::size_t>(count_u_)]; }
  double first_v() const { return knots_v_[static_cast<std::size_t>(degree_v_)]; }
  double last_v() const { return knots_v_[static_cast<std::size_t>(count_v_)]; }

  Vec3 evaluate(double u, double v) const;
  SurfaceD1 evaluate_d1(double u, double v) const;
  SurfaceD2 evaluate_d2(double u, double v) const;
  // out[k][l] = d^(k+l) S / du^k dv^l for k + l <= order <= 3.
  void derivatives(double u, double v, int order, Vec3 (&out)[4][4]) const;
  // Unit normal Su x Sv. Where the surface is degenerate (a pole: Su or Sv vanishes) the
  // limit normal from the mixed derivative; zero only where no normal exists.
  Vec3 normal(double u, double v) const;
  // The point and normal() from one evaluation of the first derivatives where the surface is
  // regular (the second derivatives only at a pole): for samplers that need both.
  SurfacePointNormal point_and_normal(double u, double v) const;

 private:
  NurbsSurface() = default;
  void validate();
  template <int Order>
  void homogeneous_derivatives(double u, double v, Vec4 (&skl)[Order + 1][Order + 1]) const;

  int degree_u_ = 0;
  int degree_v_ = 0;
  int count_u_ = 0;
  int count_v_ = 0;
  std::vector<double> knots_u_;
  std::vector<double> knots_v_;
  std::vector<Vec4> points_;
  bool rational_ = false;
  // Per-span reciprocals of knot differences (detail/basis.hpp): evaluation divides nowhere.
  std::vector<double> reciprocals_u_;
  std::vector<double> reciprocals_v_;
};

}  // namespace brep::geom
