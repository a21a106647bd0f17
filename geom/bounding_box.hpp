#pragma once
// Axis-aligned boxes in 2D and 3D.

#include <algorithm>
#include <limits>

#include <Eigen/Core>

namespace brep::geom {

template <int Dim>
struct Box {
  using Point = Eigen::Matrix<double, Dim, 1>;
  // Empty until a point is added: min > max.
  Point min = Point::Constant(std::numeric_limits<double>::infinity());
  Point max = Point::Constant(-std::numeric_limits<double>::infinity());

  bool is_empty() const { return (min.array() > max.array()).any(); }
  void extend(const Point& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Box& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  Box inflated(double by) const {
    Box b = *this;
    b.min.array() -= by;
    b.max.array() += by;
    return b;
  }
  bool contains(const Point& p, double tol = 0.0) const {
    return ((p.array() >= min.array() - tol) && (p.array() <= max.array() + tol)).all();
  }
  bool overlaps(const Box& b, double tol = 0.0) const {
    return ((min.array() <= b.max.array() + tol) && (b.min.array() <= max.array() + tol)).all();
  }
  Point center() const { return 0.5 * (min + max); }
  Point extent() const { return max - min; }
  double diagonal() const { return is_empty() ? 0.0 : (max - min).norm(); }
  // Squared distance from p to the box (0 inside).
  double squared_distance(const Point& p) const {
    const Point d = (min - p).cwiseMax(p - max).cwiseMax(Point::Zero());
    return d.squaredNorm();
  }
};

using Box2 = Box<2>;
using Box3 = Box<3>;

}  // namespace brep::geom
