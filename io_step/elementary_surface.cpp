#include "io_step/elementary_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <GeomAdaptor_Surface.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include "geom/circle.hpp"
#include "geom/line_segment.hpp"
#include "geom/reparametrization.hpp"
#include "geom/revolution.hpp"

namespace brep::io {

namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;
// A parameter range this close to a whole period (relative) is the whole period.
constexpr double kWhole = 1e-9;

geom::Vec3 vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// OCCT's frame: its x and y directions span the circles (left-handed frames included), z is
// the axis the profile climbs along.
struct Frame {
  geom::Vec3 origin, x, y, z;
};
Frame frame(const gp_Ax3& a) {
  return {vec(a.Location().XYZ()), vec(a.XDirection().XYZ()), vec(a.YDirection().XYZ()), vec(a.Direction().XYZ())};
}

// The profile (in the plane of the axis and the direction at angle u0) turned from u0 to u1,
// u being OCCT's angle; nothing when the profile's net reaches across the axis (revolve
// would turn each side its own way).
std::optional<geom::NurbsSurface> revolved(const Frame& f, const geom::NurbsCurve3& profile, double u0, double u1) {
  const geom::Vec3 x = std::cos(u0) * f.x + std::sin(u0) * f.y;
  std::vector<double> radii;
  double largest = 0.0;
  for (int i = 0; i < profile.size(); ++i) {
    radii.push_back((profile.control_point(i) - f.origin).dot(x));
    largest = std::max(largest, std::abs(radii.back()));
  }
  // Points on the axis (a sphere's poles) come out a rounding error off it.
  const double on_axis = 1e-12 * largest;
  const bool positive = std::any_of(radii.begin(), radii.end(), [&](double r) { return r > on_axis; });
  const bool negative = std::any_of(radii.begin(), radii.end(), [&](double r) { return r < -on_axis; });
  if (positive && negative) return std::nullopt;
  const geom::Vec3 normal = f.x.cross(f.y).normalized();
  const geom::NurbsSurface turned = geom::revolve(profile, f.origin, normal, u1 - u0);
  return geom::reparametrized(turned, geom::Direction::kU, u0, u1);
}

geom::Vec3 radial(const Frame& f, double u) { return std::cos(u) * f.x + std::sin(u) * f.y; }

// The surface over the rectangle, its parameter along u OCCT's angle at the knots.
std::optional<geom::NurbsSurface> revolved_surface(const GeomAdaptor_Surface& adaptor, double u0, double u1, double v0,
                                                   double v1) {
  switch (adaptor.GetType()) {
    case GeomAbs_Cylinder: {
      // P(u, v) = O + R (cos u X + sin u Y) + v Z.
      const gp_Cylinder c = adaptor.Cylinder();
      const Frame f = frame(c.Position());
      const geom::Vec3 side = f.origin + c.Radius() * radial(f, u0);
      return revolved(f, geom::line_segment<3>(side + v0 * f.z, side + v1 * f.z, v0, v1), u0, u1);
    }
    case GeomAbs_Cone: {
      // P(u, v) = O + (R + v sin a) (cos u X + sin u Y) + v cos a Z.
      const gp_Cone c = adaptor.Cone();
      const Frame f = frame(c.Position());
      const double sin_a = std::sin(c.SemiAngle()), cos_a = std::cos(c.SemiAngle());
      // Negative radii (the nappe past the apex) are points on the other side: revolve takes
      // them so.
      const double r0 = c.RefRadius() + v0 * sin_a, r1 = c.RefRadius() + v1 * sin_a;
      const geom::Vec3 x = radial(f, u0);
      return revolved(f, geom::line_segment<3>(f.origin + r0 * x + v0 * cos_a * f.z,
                                               f.origin + r1 * x + v1 * cos_a * f.z, v0, v1),
                      u0, u1);
    }
    case GeomAbs_Sphere: {
      // P(u, v) = O + R cos v (cos u X + sin u Y) + R sin v Z.
      const gp_Sphere sphere = adaptor.Sphere();
      const Frame f = frame(sphere.Position());
      return revolved(f, geom::circle_arc<3>(f.origin, radial(f, u0), f.z, sphere.Radius(), v0, v1), u0, u1);
    }
    case GeomAbs_Torus: {
      // P(u, v) = O + (R + r cos v) (cos u X + sin u Y) + r sin v Z.
      const gp_Torus t = adaptor.Torus();
      const Frame f = frame(t.Position());
      const geom::Vec3 x = radial(f, u0);
      return revolved(f, geom::circle_arc<3>(f.origin + t.MajorRadius() * x, x, f.z, t.MinorRadius(), v0, v1), u0,
                      u1);
    }
    default: return std::nullopt;
  }
}

}  // namespace

void face_range(double period, double lo, double hi, double& a, double& b) {
  if (period > 0.0 && b - a >= period * (1.0 - kWhole)) {
    a = lo, b = hi;
  } else if (period > 0.0) {
    b = std::min(b, a + period);
  } else {
    a = std::max(a, lo), b = std::min(b, hi);
  }
}

std::optional<ElementarySurface> elementary_surface(const Handle(Geom_Surface)& s, double u0, double u1, double v0,
                                                    double v1) {
  if (s.IsNull()) return std::nullopt;
  const GeomAdaptor_Surface adaptor(s);
  const GeomAbs_SurfaceType type = adaptor.GetType();
  if (type != GeomAbs_Cylinder && type != GeomAbs_Cone && type != GeomAbs_Sphere && type != GeomAbs_Torus) {
    return std::nullopt;
  }
  const bool angular_v = type == GeomAbs_Sphere || type == GeomAbs_Torus;
  const double period_v = type == GeomAbs_Torus ? kTurn : 0.0;
  // A face over more than a turn (a thread's helical strip) lies on a patch that covers the
  // surface more than once, over the face's own range; whole turns start where the face does,
  // so that its loops lie inside.
  const auto turns = [](double& a, double& b) {
    if (b - a <= kTurn * (1.0 + kWhole)) face_range(kTurn, a, a + kTurn, a, b);
  };
  turns(u0, u1);
  if (type == GeomAbs_Sphere) {
    face_range(0.0, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi, v0, v1);
  } else if (type == GeomAbs_Torus) {
    turns(v0, v1);
  }
  if (!(u1 > u0) || !(v1 > v0) || !std::isfinite(v0) || !std::isfinite(v1)) return std::nullopt;
  std::optional<geom::NurbsSurface> surface = revolved_surface(adaptor, u0, u1, v0, v1);
  if (!surface) return std::nullopt;
  return ElementarySurface{std::move(*surface), geom::CoordinateMap::arc(u0, u1),
                           angular_v ? geom::CoordinateMap::arc(v0, v1) : geom::CoordinateMap::identity(), kTurn,
                           period_v};
}

}  // namespace brep::io
