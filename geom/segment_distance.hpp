#pragma once
// The distance from a point to a straight segment, in the plane or in space.

#include <algorithm>

#include <Eigen/Core>

namespace brep::geom {

// Distance from x to the segment [a, b]; `along` gets the fraction of the way from a to the
// nearest point (0 for a degenerate segment).
template <typename Derived>
double distance_to_segment(const Eigen::MatrixBase<Derived>& x, const Eigen::MatrixBase<Derived>& a,
                           const Eigen::MatrixBase<Derived>& b, double* along = nullptr) {
  const auto ab = (b - a).eval();
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  if (along) *along = t;
  return (x - (a + t * ab)).norm();
}

}  // namespace brep::geom
