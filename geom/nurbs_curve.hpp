#pragma once
// Rational B-spline curves in 2D (trim curves, pcurves) and 3D (edges), always clamped.
// Control points are stored homogeneous, (w*x, w*y[, w*z], w), which is what evaluation,
// knot insertion and subdivision work on; the accessors give Euclidean points and weights.

#include <vector>

#include "geom/vec.hpp"

namespace brep::geom {

template <int Dim>
class NurbsCurve {
 public:
  static_assert(Dim == 2 || Dim == 3);
  using Point = Eigen::Matrix<double, Dim, 1>;
  using HPoint = Eigen::Matrix<double, Dim + 1, 1>;

  // Throws brep::Error when the knots break a rule (validate_knots), a coordinate is not
  // finite, or a weight is not finite and positive. No weights: a polynomial curve.
  NurbsCurve(int degree, std::vector<double> knots, std::vector<Point> points,
             std::vector<double> weights = {});
  static NurbsCurve from_homogeneous(int degree, std::vector<double> knots, std::vector<HPoint> points);

  int degree() const { return degree_; }
  int size() const { return static_cast<int>(points_.size()); }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<HPoint>& homogeneous_points() const { return points_; }
  Point control_point(int i) const;
  double weight(int i) const { return points_[static_cast<std::size_t>(i)][Dim]; }
  std::vector<Point> control_points() const;
  std::vector<double> weights() const;
  // True unless every weight is exactly 1.
  bool is_rational() const { return rational_; }
  double first_param() const { return knots_[static_cast<std::size_t>(degree_)]; }
  double last_param() const { return knots_[points_.size()]; }

  Point evaluate(double u) const;
  // out[k] = the k-th derivative at u for k = 0..order (any order; above the degree of a
  // polynomial curve they vanish). Rational derivatives by the quotient rule.
  void derivatives(double u, int order, Point* out) const;
  Point derivative(double u, int k) const;
  // Unit tangent; zero vector where the curve is degenerate (a point).
  Point tangent(double u) const;

 private:
  NurbsCurve() = default;
  void validate();

  int degree_ = 0;
  std::vector<double> knots_;
  std::vector<HPoint> points_;
  bool rational_ = false;
};

using NurbsCurve2 = NurbsCurve<2>;
using NurbsCurve3 = NurbsCurve<3>;

extern template class NurbsCurve<2>;
extern template class NurbsCurve<3>;

}  // namespace brep::geom
