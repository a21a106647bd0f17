#include "tests/support/analytic_surfaces.hpp"

#include <cmath>
#include <numbers>

#include "geom/circle.hpp"
#include "geom/revolution.hpp"

namespace brep::test {

geom::NurbsSurface plane_surface(const Vec3& origin, const Vec3& du, const Vec3& dv) {
  return geom::NurbsSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                            {origin, Vec3(origin + dv), Vec3(origin + du), Vec3(origin + du + dv)});
}

namespace {

Vec3 any_perpendicular(const Vec3& axis) {
  const Vec3 t = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return axis.cross(t).normalized();
}

}  // namespace

geom::NurbsSurface cylinder_surface(const Vec3& origin, const Vec3& axis, double r, double z0, double z1) {
  const Vec3 x = any_perpendicular(axis);
  const geom::NurbsCurve3 line(1, {0, 0, 1, 1}, {Vec3(origin + r * x + z0 * axis), Vec3(origin + r * x + z1 * axis)});
  return geom::revolve(line, origin, axis, 2.0 * std::numbers::pi);
}

geom::NurbsSurface cone_surface(const Vec3& apex, const Vec3& axis, double angle, double z0, double z1) {
  const Vec3 x = any_perpendicular(axis);
  const double t = std::tan(angle);
  const geom::NurbsCurve3 line(1, {0, 0, 1, 1},
                               {Vec3(apex + z0 * t * x + z0 * axis), Vec3(apex + z1 * t * x + z1 * axis)});
  return geom::revolve(line, apex, axis, 2.0 * std::numbers::pi);
}

geom::NurbsSurface torus_surface(const Vec3& center, double major, double minor) {
  const geom::NurbsCurve3 tube =
      geom::circle<3>(Vec3(center + major * Vec3::UnitX()), Vec3::UnitX(), Vec3::UnitZ(), minor);
  return geom::revolve(tube, center, Vec3::UnitZ(), 2.0 * std::numbers::pi);
}

geom::NurbsSurface tilted_sphere(const Vec3& center, double r, const Vec3& axis) {
  const Vec3 z = axis.normalized();
  return geom::sphere_surface(center, r, z, any_perpendicular(z));
}

}  // namespace brep::test
