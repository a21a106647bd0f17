#include "stress/shape_spec.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace brep::stress {

namespace {

constexpr double kPi = std::numbers::pi;

std::string triple(const geom::Vec3& v) { return fmt::format("{:.17g},{:.17g},{:.17g}", v.x(), v.y(), v.z()); }

}  // namespace

std::string_view to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kBox: return "box";
    case ShapeKind::kSphere: return "sphere";
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kCone: return "cone";
    case ShapeKind::kTorus: return "torus";
    case ShapeKind::kBlob: return "blob";
  }
  return "?";
}

Solid make_solid(const ShapeSpec& s, const Tolerance& tol) {
  const geom::Vec3& p = s.size;
  switch (s.kind) {
    case ShapeKind::kBox: return make_box(p, s.at, tol);
    case ShapeKind::kSphere: return make_sphere(p.x(), s.at, tol);
    case ShapeKind::kCylinder: return make_cylinder(p.x(), p.y(), s.at, tol);
    case ShapeKind::kCone: return make_cone(p.x(), p.y(), p.z(), s.at, tol);
    case ShapeKind::kTorus: return make_torus(p.x(), p.y(), s.at, tol);
    case ShapeKind::kBlob: return make_blob(p.x(), p.y(), s.blob_seed, s.at, tol);
  }
  return {};
}

std::optional<double> closed_volume(const ShapeSpec& s) {
  const geom::Vec3& p = s.size;
  switch (s.kind) {
    case ShapeKind::kBox: return p.x() * p.y() * p.z();
    case ShapeKind::kSphere: return 4.0 / 3.0 * kPi * p.x() * p.x() * p.x();
    case ShapeKind::kCylinder: return kPi * p.x() * p.x() * p.y();
    case ShapeKind::kCone: return kPi * p.z() * (p.x() * p.x() + p.x() * p.y() + p.y() * p.y()) / 3.0;
    case ShapeKind::kTorus: return 2.0 * kPi * kPi * p.x() * p.y() * p.y();
    case ShapeKind::kBlob: return std::nullopt;
  }
  return std::nullopt;
}

geom::Vec3 local_centre(const ShapeSpec& s) {
  switch (s.kind) {
    case ShapeKind::kBox: return s.size / 2.0;
    case ShapeKind::kCylinder: return geom::Vec3(0, 0, s.size.y() / 2.0);
    case ShapeKind::kCone: return geom::Vec3(0, 0, s.size.z() / 2.0);
    default: return geom::Vec3::Zero();
  }
}

double bounding_radius(const ShapeSpec& s) {
  const geom::Vec3& p = s.size;
  switch (s.kind) {
    case ShapeKind::kBox: return p.norm() / 2.0;
    case ShapeKind::kSphere: return p.x();
    case ShapeKind::kCylinder: return std::hypot(p.x(), p.y() / 2.0);
    case ShapeKind::kCone: return std::hypot(std::max(p.x(), p.y()), p.z() / 2.0);
    case ShapeKind::kTorus: return p.x() + p.y();
    case ShapeKind::kBlob: return p.x() * (1.0 + p.y());
  }
  return 0.0;
}

ShapeSpec scaled(const ShapeSpec& s, double factor) {
  ShapeSpec out = s;
  out.at.origin = s.at.origin * factor;
  if (s.kind == ShapeKind::kBlob) {
    out.size.x() *= factor;  // the roughness is a fraction of the radius
  } else {
    out.size = s.size * factor;
  }
  return out;
}

std::string make_arguments(const ShapeSpec& s) {
  const geom::Vec3& p = s.size;
  std::string shape;
  switch (s.kind) {
    case ShapeKind::kBox: shape = fmt::format("box --size {}", triple(p)); break;
    case ShapeKind::kSphere: shape = fmt::format("sphere --radius {:.17g}", p.x()); break;
    case ShapeKind::kCylinder: shape = fmt::format("cylinder --radius {:.17g} --height {:.17g}", p.x(), p.y()); break;
    case ShapeKind::kCone:
      shape = fmt::format("cone --radius {:.17g} --top-radius {:.17g} --height {:.17g}", p.x(), p.y(), p.z());
      break;
    case ShapeKind::kTorus: shape = fmt::format("torus --major {:.17g} --minor {:.17g}", p.x(), p.y()); break;
    case ShapeKind::kBlob:
      shape = fmt::format("blob --radius {:.17g} --roughness {:.17g} --seed {}", p.x(), p.y(), s.blob_seed);
      break;
  }
  return fmt::format("{} --center {} --axis {} --ref {}", shape, triple(s.at.origin), triple(s.at.axis),
                     triple(s.at.ref_direction));
}

}  // namespace brep::stress
