#include "render/camera.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::render {

namespace {

constexpr double kMargin = 1.08;                                  // of the bounding sphere's radius
constexpr double kFieldOfView = 30.0 * std::numbers::pi / 180.0;  // vertical, perspective

}  // namespace

pmc::Ray Camera::ray(double x, double y) const {
  const double sx = (2.0 * x - 1.0) * half_width;
  const double sy = (1.0 - 2.0 * y) * half_height;
  if (projection == Projection::kOrthographic) return {eye + sx * right + sy * up, forward};
  return {eye, (forward + sx * right + sy * up).normalized()};
}

double Camera::pixel_size(int width, double distance_to_centre) const {
  const double plane = 2.0 * half_width / std::max(1, width);
  return projection == Projection::kOrthographic ? plane : plane * distance_to_centre;
}

geom::Vec3 view_direction(const std::string& view) {
  if (view == "iso") return geom::Vec3(-1, 1, -1).normalized();  // from +x, -y, +z: z up, x to the right
  if (view == "front") return geom::Vec3(0, 1, 0);               // from -y
  if (view == "top") return geom::Vec3(0, 0, -1);                // from +z
  if (view == "right") return geom::Vec3(-1, 0, 0);              // from +x
  std::istringstream in(view);
  geom::Vec3 d;
  char c1 = 0, c2 = 0;
  if (in >> d.x() >> c1 >> d.y() >> c2 >> d.z() && c1 == ',' && c2 == ',' && (in >> std::ws).eof() && d.allFinite() &&
      d.norm() > 0.0) {
    return d.normalized();
  }
  throw Error(ErrorCode::kInvalidArgument,
              fmt::format("view '{}' is not iso, front, top, right or a direction DX,DY,DZ", view));
}

Camera frame(const geom::Box3& box, const geom::Vec3& direction, Projection projection, double aspect) {
  const geom::Vec3 centre = box.is_empty() ? geom::Vec3::Zero() : box.center();
  const double radius = std::max(box.is_empty() ? 1.0 : 0.5 * box.diagonal(), 1e-12);
  Camera c;
  c.projection = projection;
  c.forward = direction.normalized();
  // z up on the image, unless looking along z; then y.
  const geom::Vec3 world_up = std::abs(c.forward.z()) > 0.999 ? geom::Vec3(0, 1, 0) : geom::Vec3(0, 0, 1);
  c.right = c.forward.cross(world_up).normalized();
  c.up = c.right.cross(c.forward);
  const double fit = kMargin * radius;
  if (projection == Projection::kOrthographic) {
    c.half_height = aspect >= 1.0 ? fit : fit / aspect;
    c.half_width = c.half_height * aspect;
    c.eye = centre - 2.0 * radius * c.forward;
  } else {
    const double tan_half = std::tan(0.5 * kFieldOfView);
    c.half_height = aspect >= 1.0 ? tan_half : tan_half / aspect;
    c.half_width = c.half_height * aspect;
    const double distance = fit / std::sin(std::atan(std::min(c.half_width, c.half_height)));
    c.eye = centre - distance * c.forward;
  }
  return c;
}

}  // namespace brep::render
