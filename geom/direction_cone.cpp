#include "geom/direction_cone.hpp"

#include <algorithm>

namespace brep::geom {

template <int Dim>
DirectionCone<Dim> cone_of(std::span<const Eigen::Matrix<double, Dim, 1>> vectors) {
  using V = Eigen::Matrix<double, Dim, 1>;
  DirectionCone<Dim> cone;
  double largest = 0.0;
  for (const V& v : vectors) largest = std::max(largest, v.norm());
  if (!(largest > 0.0)) return cone;
  V sum = V::Zero();
  for (const V& v : vectors) {
    const double n = v.norm();
    if (!(n > 1e-12 * largest)) return cone;
    sum += v / n;
  }
  if (!(sum.norm() > 0.0)) return cone;
  cone.axis = sum.normalized();
  double min_cos = 1.0;
  for (const V& v : vectors) min_cos = std::min(min_cos, cone.axis.dot(v) / v.norm());
  if (!(min_cos > 0.0)) return cone;
  cone.angle = std::acos(std::min(1.0, min_cos));
  cone.valid = true;
  return cone;
}

template DirectionCone<2> cone_of<2>(std::span<const Eigen::Matrix<double, 2, 1>>);
template DirectionCone<3> cone_of<3>(std::span<const Eigen::Matrix<double, 3, 1>>);

}  // namespace brep::geom
