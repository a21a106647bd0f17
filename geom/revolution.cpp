#include "geom/revolution.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/circle.hpp"

namespace brep::geom {

NurbsSurface revolve(const NurbsCurve3& profile, const Vec3& axis_origin, const Vec3& axis_direction, double angle) {
  if (!(std::abs(axis_direction.norm() - 1.0) < 1e-12)) {
    throw Error(ErrorCode::kInvalidArgument, "revolve: the axis direction is not a unit vector");
  }
  const UnitArc arc = unit_arc(0.0, angle);
  const int cu = static_cast<int>(arc.points.size());
  const int cv = profile.size();
  std::vector<Vec4> net(static_cast<std::size_t>(cu * cv));
  for (int j = 0; j < cv; ++j) {
    const Vec3 p = profile.control_point(j);
    const double w = profile.weight(j);
    const Vec3 on_axis = axis_origin + (p - axis_origin).dot(axis_direction) * axis_direction;
    const Vec3 radial = p - on_axis;
    const double r = radial.norm();
    // On the axis the whole circle collapses to the point: any frame serves.
    const Vec3 x = r > 0.0 ? Vec3(radial / r) : Vec3::Zero();
    const Vec3 y = axis_direction.cross(x);
    for (int i = 0; i < cu; ++i) {
      const auto& q = arc.points[static_cast<std::size_t>(i)];
      const double wi = arc.weights[static_cast<std::size_t>(i)] * w;
      const Vec3 point = on_axis + r * (q.x() * x + q.y() * y);
      net[static_cast<std::size_t>(i * cv + j)] = Vec4(wi * point.x(), wi * point.y(), wi * point.z(), wi);
    }
  }
  return NurbsSurface::from_homogeneous(2, profile.degree(), arc.knots, profile.knots(), cu, cv, std::move(net));
}

NurbsSurface sphere_surface(const Vec3& center, double radius, const Vec3& axis, const Vec3& x_axis) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("sphere: radius {} is not positive", radius));
  }
  const NurbsCurve3 meridian =
      circle_arc<3>(center, x_axis, axis, radius, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi);
  return revolve(meridian, center, axis, 2.0 * std::numbers::pi);
}

}  // namespace brep::geom
