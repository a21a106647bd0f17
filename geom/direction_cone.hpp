#pragma once
// Cones of directions: every positive combination of some vectors (a Bezier piece's hodograph
// or normal-numerator coefficients) lies within the cone around their mean direction. Tests of
// tangent and normal cones in curve/curve and surface/surface intersection use them.

#include <cmath>
#include <span>

#include <Eigen/Core>

namespace brep::geom {

template <int Dim>
struct DirectionCone {
  Eigen::Matrix<double, Dim, 1> axis = Eigen::Matrix<double, Dim, 1>::Zero();
  double angle = 0.0;  // half-angle in radians
  bool valid = false;  // false when a vector vanishes (below 1e-12 of the largest) or they span a half-space
};

template <int Dim>
DirectionCone<Dim> cone_of(std::span<const Eigen::Matrix<double, Dim, 1>> vectors);

// Whether no line is parallel to a direction of both cones (directions taken as lines, sign
// ignored): the half-angles sum below the angle between the axes.
template <int Dim>
bool separated_as_lines(const DirectionCone<Dim>& a, const DirectionCone<Dim>& b) {
  if (!a.valid || !b.valid) return false;
  return a.angle + b.angle < std::acos(std::min(1.0, std::abs(a.axis.dot(b.axis))));
}

}  // namespace brep::geom
