#pragma once
// Points and vectors of the engine are Eigen's fixed-size types.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace brep::geom {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;

}  // namespace brep::geom
