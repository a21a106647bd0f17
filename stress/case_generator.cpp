// The stress families: each draws one variant of its configuration with random sizes and a
// random placement, and states the intersection volume where a closed form gives it.

#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/error.hpp"
#include "stress/closed_forms.hpp"
#include "stress/detail/draw.hpp"
#include "stress/stress_case.hpp"

namespace brep::stress {

namespace {

using detail::Draw;
using geom::Vec3;
using Op = boolean::Operation;
constexpr double kPi = std::numbers::pi;

constexpr std::array<std::string_view, kFamilyCount> kFamilyNames{
    "general", "point-contact", "curve-tangent", "coincident", "shared-edge", "near-coincident",
    "tiny-overlap", "nested", "pole-seam", "extreme", "repeated"};

// A right-handed frame; shapes are placed in it by local coordinates.
struct Frame {
  Vec3 o = Vec3::Zero(), x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  Vec3 at(const Vec3& p) const { return o + p.x() * x + p.y() * y + p.z() * z; }
  Vec3 dir(const Vec3& d) const { return d.x() * x + d.y() * y + d.z() * z; }
};

Frame random_frame(Draw& draw, const Vec3& origin = Vec3::Zero()) {
  Frame f;
  f.o = origin;
  f.z = draw.unit_vector();
  Vec3 r = draw.unit_vector();
  while (std::abs(r.dot(f.z)) > 0.9) r = draw.unit_vector();
  f.x = (r - r.dot(f.z) * f.z).normalized();
  f.y = f.z.cross(f.x);
  return f;
}

// The shape with its local origin at `origin` (local to f), local z along `axis` and local x
// along `ref` (both local to f).
ShapeSpec placed(ShapeSpec s, const Frame& f, const Vec3& origin, const Vec3& axis = Vec3::UnitZ(),
                 const Vec3& ref = Vec3::UnitX()) {
  s.at = Placement{f.at(origin), f.dir(axis), f.dir(ref)};
  return s;
}

// The shape with its middle (local_centre) at `centre` (local to f).
ShapeSpec centred(ShapeSpec s, const Frame& f, const Vec3& centre) {
  Frame g = f;
  g.o = f.at(centre);
  return placed(s, g, -local_centre(s));
}

ShapeSpec box(const Vec3& size) { return {ShapeKind::kBox, size, {}, 1}; }
ShapeSpec sphere(double r) { return {ShapeKind::kSphere, Vec3(r, 0, 0), {}, 1}; }
ShapeSpec cylinder(double r, double h) { return {ShapeKind::kCylinder, Vec3(r, h, 0), {}, 1}; }
ShapeSpec cone(double r0, double r1, double h) { return {ShapeKind::kCone, Vec3(r0, r1, h), {}, 1}; }
ShapeSpec torus(double major, double minor) { return {ShapeKind::kTorus, Vec3(major, minor, 0), {}, 1}; }

// A primitive of any kind about `scale` across (bounding radius at most 1.4 scale).
ShapeSpec random_shape(Draw& draw, double scale = 1.0, bool blobs = true) {
  const int kind = draw.pick(blobs ? 6 : 5);
  ShapeSpec s;
  switch (kind) {
    case 0: s = box(Vec3(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6))); break;
    case 1: s = sphere(draw.uniform(0.5, 1.1)); break;
    case 2: s = cylinder(draw.uniform(0.3, 0.7), draw.uniform(1.0, 2.2)); break;
    case 3: s = cone(draw.uniform(0.4, 0.9), draw.coin() ? 0.0 : draw.uniform(0.1, 0.5), draw.uniform(0.8, 1.8)); break;
    case 4: s = torus(draw.uniform(0.7, 1.0), draw.uniform(0.15, 0.35)); break;
    default:
      s = {ShapeKind::kBlob, Vec3(draw.uniform(0.6, 1.0), draw.uniform(0.05, 0.25), 0), {}, 1 + draw.bits() % 1000};
  }
  return scaled(s, scale);
}

StressCase pair(std::string what, const ShapeSpec& a, const ShapeSpec& b, std::optional<double> intersection) {
  StressCase c;
  c.what = std::move(what);
  c.first = a;
  c.steps.push_back({b, Op::kUnion, closed_volume(a), intersection});
  return c;
}

StressCase general(Draw& draw) {
  const ShapeSpec a = centred(random_shape(draw), random_frame(draw), Vec3::Zero());
  const ShapeSpec b = centred(random_shape(draw), random_frame(draw), draw.in_ball(0.7));
  return pair(fmt::format("{} and {} in general position", to_string(a.kind), to_string(b.kind)), a, b, std::nullopt);
}

StressCase point_contact(Draw& draw) {
  const Frame f = random_frame(draw);
  switch (draw.pick(6)) {
    case 0: {
      const double r1 = draw.uniform(0.5, 1.2), r2 = draw.uniform(0.3, 1.2);
      return pair("spheres touching outside at a point", centred(sphere(r1), f, Vec3::Zero()),
                  centred(sphere(r2), random_frame(draw, f.at(Vec3(0, 0, r1 + r2))), Vec3::Zero()), 0.0);
    }
    case 1: {
      const double r1 = draw.uniform(0.8, 1.2), r2 = r1 * draw.uniform(0.2, 0.8);
      return pair("a sphere touching the inside of a sphere at a point", centred(sphere(r1), f, Vec3::Zero()),
                  centred(sphere(r2), random_frame(draw, f.at(Vec3(0, 0, r1 - r2))), Vec3::Zero()),
                  *closed_volume(sphere(r2)));
    }
    case 2: {
      const Vec3 s(draw.uniform(1, 2), draw.uniform(1, 2), draw.uniform(0.5, 1.5));
      const double r = draw.uniform(0.2, 1.0);
      const Vec3 touch(draw.uniform(0.1, 0.9) * s.x(), draw.uniform(0.1, 0.9) * s.y(), s.z());
      return pair("a sphere resting on a box face", placed(box(s), f, Vec3::Zero()),
                  centred(sphere(r), random_frame(draw, f.at(touch + Vec3(0, 0, r))), Vec3::Zero()), 0.0);
    }
    case 3: {
      const Vec3 s(draw.uniform(0.5, 1.5), draw.uniform(0.5, 1.5), draw.uniform(0.5, 1.5));
      const double r = draw.uniform(0.2, 1.0);
      const Vec3 out = Vec3(draw.uniform(0.2, 1), draw.uniform(0.2, 1), draw.uniform(0.2, 1)).normalized();
      return pair("a sphere touching a box corner", placed(box(s), f, Vec3::Zero()),
                  centred(sphere(r), random_frame(draw, f.at(s + r * out)), Vec3::Zero()), 0.0);
    }
    case 4: {
      const Vec3 s(draw.uniform(1, 2), draw.uniform(1, 2), draw.uniform(0.5, 1.5));
      const double h = draw.uniform(0.5, 1.5);
      const Vec3 apex(draw.uniform(0.1, 0.9) * s.x(), draw.uniform(0.1, 0.9) * s.y(), 0.0);
      return pair("a cone's apex on a box face", placed(box(s), f, Vec3::Zero()),
                  placed(cone(draw.uniform(0.3, 1.0), 0.0, h), f, apex - Vec3(0, 0, h)), 0.0);
    }
    default: {
      const double rc = draw.uniform(0.3, 0.8), h = draw.uniform(1.5, 2.5), rs = draw.uniform(0.2, 0.6);
      return pair("a sphere touching a cylinder's side", placed(cylinder(rc, h), f, Vec3::Zero()),
                  centred(sphere(rs), random_frame(draw, f.at(Vec3(rc + rs, 0, h / 2))), Vec3::Zero()), 0.0);
    }
  }
}

StressCase curve_tangent(Draw& draw) {
  const Frame f = random_frame(draw);
  switch (draw.pick(7)) {
    case 0:
    case 1: {
      const bool inside = draw.coin();
      const Vec3 s(draw.uniform(1.5, 2.5), draw.uniform(1, 2), draw.uniform(1, 2));
      const double r = draw.uniform(0.2, 0.4) * std::min(s.y(), s.z()), len = s.x() * draw.uniform(0.5, 0.9);
      const ShapeSpec c = placed(cylinder(r, len), f, Vec3((s.x() - len) / 2, inside ? r : -r, s.z() / 2),
                                 Vec3::UnitX(), Vec3::UnitY());
      return pair(inside ? "a cylinder inside a box touching a face along a line"
                         : "a cylinder lying on a box face along a line",
                  placed(box(s), f, Vec3::Zero()), c, inside ? *closed_volume(c) : 0.0);
    }
    case 2: {
      const double r = draw.uniform(0.3, 0.8), h = draw.uniform(2.5, 4) * r;
      const ShapeSpec s = centred(sphere(r), random_frame(draw, f.at(Vec3(0, 0, draw.uniform(r * 1.1, h - r * 1.1)))),
                                  Vec3::Zero());
      return pair("a sphere inscribed in a cylinder (a circle of contact)", placed(cylinder(r, h), f, Vec3::Zero()), s,
                  *closed_volume(s));
    }
    case 3: {
      const double rc = draw.uniform(0.8, 1.2), minor = rc * draw.uniform(0.1, 0.3), h = draw.uniform(0.5, 1.5);
      return pair("a torus whose equator is a cylinder's cap edge", placed(cylinder(rc, h), f, Vec3::Zero()),
                  placed(torus(rc - minor, minor), f, Vec3(0, 0, h), Vec3::UnitZ(), Vec3::UnitY()),
                  kPi * kPi * (rc - minor) * minor * minor);
    }
    case 4: {
      const double r1 = draw.uniform(0.3, 0.7), r2 = draw.uniform(0.3, 0.7);
      return pair("parallel cylinders touching along a line", placed(cylinder(r1, 2.0), f, Vec3::Zero()),
                  placed(cylinder(r2, 2.0), f, Vec3(r1 + r2, 0, draw.uniform(-1, 1))), 0.0);
    }
    case 5: {
      const double r1 = draw.uniform(0.5, 1.0), r2 = r1 * draw.uniform(0.2, 0.8);
      const ShapeSpec inner = placed(cylinder(r2, 1.0), f, Vec3(r1 - r2, 0, 0.5), Vec3::UnitZ(), Vec3::UnitY());
      return pair("a cylinder touching the inside of a cylinder along a line", placed(cylinder(r1, 2.0), f, Vec3::Zero()),
                  inner, *closed_volume(inner));
    }
    default: {
      const double r = draw.uniform(0.4, 0.9), h = draw.uniform(1.5, 2.5);
      const ShapeSpec c = placed(cone(r, 0.0, draw.uniform(0.3, 0.9) * h * 0.5), f, Vec3(0, 0, h * 0.4));
      return pair("a cone's base circle on a cylinder's side", placed(cylinder(r, h), f, Vec3::Zero()), c,
                  *closed_volume(c));
    }
  }
}

StressCase coincident(Draw& draw) {
  const Frame f = random_frame(draw);
  const Vec3 s(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6));
  switch (draw.pick(7)) {
    case 0: {
      const ShapeSpec a = centred(random_shape(draw), f, Vec3::Zero());
      return pair(fmt::format("identical {}s", to_string(a.kind)), a, a, closed_volume(a));
    }
    case 1:
      return pair("boxes sharing a whole face", placed(box(s), f, Vec3::Zero()), placed(box(s), f, Vec3(s.x(), 0, 0)), 0.0);
    case 2: {
      const Vec3 t(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), s.z());
      const Vec3 d(draw.uniform(-0.8, 0.8) * t.x(), draw.uniform(-0.8, 0.8) * t.y(), 0.0);
      return pair("boxes overlapping with coplanar faces", placed(box(s), f, Vec3::Zero()), placed(box(t), f, d),
                  overlap(0, s.x(), d.x(), d.x() + t.x()) * overlap(0, s.y(), d.y(), d.y() + t.y()) * s.z());
    }
    case 3: {
      const Vec3 t(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6));
      const Vec3 d(draw.uniform(-0.8, 0.8) * t.x(), draw.uniform(-0.8, 0.8) * t.y(), s.z());
      return pair("a box standing on part of a box face", placed(box(s), f, Vec3::Zero()), placed(box(t), f, d), 0.0);
    }
    case 4: {
      const double r = draw.uniform(0.3, 0.8), h1 = draw.uniform(1, 2), h2 = draw.uniform(1, 2), z = draw.uniform(-0.8, 0.8) * h2;
      return pair("coaxial cylinders of one radius", placed(cylinder(r, h1), f, Vec3::Zero()),
                  placed(cylinder(r, h2), f, Vec3(0, 0, z), Vec3::UnitZ(), Vec3(draw.uniform(-1, 1), 1, 0)),
                  kPi * r * r * overlap(0, h1, z, z + h2));
    }
    case 5: {
      const bool down = draw.coin();
      const double r = draw.uniform(0.1, 0.4) * std::min(s.x(), s.y()), h = draw.uniform(0.3, 0.9) * s.z();
      const Vec3 foot(draw.uniform(0.45, 0.55) * s.x(), draw.uniform(0.45, 0.55) * s.y(), down ? s.z() - h : s.z());
      const ShapeSpec c = placed(cylinder(r, h), f, foot);
      return pair(down ? "a cylinder sunk into a box, its cap in the box's face" : "a cylinder standing on a box face",
                  placed(box(s), f, Vec3::Zero()), c, down ? *closed_volume(c) : 0.0);
    }
    default: {
      const double r = draw.uniform(0.5, 1.2);
      const ShapeSpec a = centred(sphere(r), f, Vec3::Zero());
      return pair("one sphere parametrised twice (different poles and seams)", a,
                  centred(sphere(r), random_frame(draw, f.o), Vec3::Zero()), closed_volume(a));
    }
  }
}

StressCase shared_edge(Draw& draw) {
  const Frame f = random_frame(draw);
  const Vec3 s(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6));
  switch (draw.pick(4)) {
    case 0:
      return pair("boxes touching along an edge", placed(box(s), f, Vec3::Zero()),
                  placed(box(s), f, Vec3(s.x(), s.y(), 0)), 0.0);
    case 1:
      return pair("boxes touching at a vertex", placed(box(s), f, Vec3::Zero()), placed(box(s), f, s), 0.0);
    case 2: {
      const double bx = draw.uniform(0.6, 1.6), dx = draw.uniform(-0.8, 0.8) * bx;
      return pair("boxes overlapping along four edges", placed(box(s), f, Vec3::Zero()),
                  placed(box(Vec3(bx, s.y(), s.z())), f, Vec3(dx, 0, 0)), overlap(0, s.x(), dx, dx + bx) * s.y() * s.z());
    }
    default: {
      const double r = draw.uniform(0.2, 0.9) * std::min(s.y(), s.z()), margin = draw.uniform(0.1, 0.5);
      const double turn = draw.uniform(0, 2 * kPi);  // where the seam lies
      return pair("a cylinder about a box edge", placed(box(s), f, Vec3::Zero()),
                  placed(cylinder(r, s.x() + 2 * margin), f, Vec3(-margin, 0, 0), Vec3::UnitX(),
                         Vec3(0, std::cos(turn), std::sin(turn))),
                  kPi * r * r * s.x() / 4.0);
    }
  }
}

StressCase near_coincident(Draw& draw, double tol) {
  const Frame f = random_frame(draw);
  const double factor = std::array{0.1, 1.0, 10.0}[static_cast<std::size_t>(draw.pick(3))];
  const double delta = (draw.coin() ? 1.0 : -1.0) * factor * tol;  // > 0: overlap, < 0: gap
  const std::string by = fmt::format("{} {}x the tolerance", delta > 0 ? "overlapping by" : "apart by", factor);
  const Vec3 s(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6));
  switch (draw.pick(5)) {
    case 0: {
      const Vec3 d(s.x() - delta, draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5));
      return pair("boxes side by side " + by, placed(box(s), f, Vec3::Zero()), placed(box(s), f, d),
                  std::max(0.0, delta) * overlap(0, s.y(), d.y(), d.y() + s.y()) * overlap(0, s.z(), d.z(), d.z() + s.z()));
    }
    case 1: {
      const Vec3 d(draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5), std::abs(delta));
      return pair(fmt::format("boxes with top faces {}x the tolerance apart", factor), placed(box(s), f, Vec3::Zero()),
                  placed(box(s), f, d),
                  overlap(0, s.x(), d.x(), d.x() + s.x()) * overlap(0, s.y(), d.y(), d.y() + s.y()) * (s.z() - d.z()));
    }
    case 2: {
      const double r = draw.uniform(0.5, 1.2);
      return pair(fmt::format("concentric spheres, radii {}x the tolerance apart", factor),
                  centred(sphere(r), f, Vec3::Zero()), centred(sphere(r + delta), random_frame(draw, f.o), Vec3::Zero()),
                  *closed_volume(sphere(std::min(r, r + delta))));
    }
    case 3: {
      const double r = draw.uniform(0.3, 0.8);
      // Seams at one angle, or turned apart (the cut rings then start elsewhere than the rims).
      const double seam = draw.coin() ? 0.0 : draw.uniform(0.2, 3.0);
      return pair(fmt::format("coaxial cylinders, radii {}x the tolerance apart", factor),
                  placed(cylinder(r, 2.0), f, Vec3::Zero()),
                  placed(cylinder(r + delta, 1.0), f, Vec3(0, 0, 0.5), Vec3::UnitZ(), Vec3(std::cos(seam), std::sin(seam), 0)),
                  kPi * std::pow(std::min(r, r + delta), 2));
    }
    default: {
      const double r = draw.uniform(0.3, 0.8);
      const Vec3 centre(draw.uniform(0.3, 0.7) * s.x(), draw.uniform(0.3, 0.7) * s.y(), s.z() + r - delta);
      return pair("a sphere on a box face " + by, placed(box(s), f, Vec3::Zero()),
                  centred(sphere(r), random_frame(draw, f.at(centre)), Vec3::Zero()),
                  ball_cap_volume(r, std::max(0.0, delta)));
    }
  }
}

StressCase tiny_overlap(Draw& draw) {
  const Frame f = random_frame(draw);
  const double eps = draw.log_uniform(-6, -3);
  const std::string by = fmt::format("overlapping by {:.2g}", eps);
  switch (draw.pick(4)) {
    case 0: {
      const Vec3 s(draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6), draw.uniform(0.6, 1.6));
      const Vec3 d(s.x() - eps, draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5));
      return pair("boxes " + by, placed(box(s), f, Vec3::Zero()), placed(box(s), f, d),
                  eps * overlap(0, s.y(), d.y(), d.y() + s.y()) * overlap(0, s.z(), d.z(), d.z() + s.z()));
    }
    case 1: {
      const double r1 = draw.uniform(0.5, 1.2), r2 = draw.uniform(0.3, 1.2), d = r1 + r2 - eps;
      return pair("spheres " + by, centred(sphere(r1), f, Vec3::Zero()),
                  centred(sphere(r2), random_frame(draw, f.at(Vec3(0, 0, d))), Vec3::Zero()), ball_lens_volume(r1, r2, d));
    }
    case 2: {
      const Vec3 s(draw.uniform(1, 2), draw.uniform(1, 2), draw.uniform(0.5, 1.5));
      const double r = draw.uniform(0.2, 0.8);
      const Vec3 centre(draw.uniform(0.3, 0.7) * s.x(), draw.uniform(0.3, 0.7) * s.y(), s.z() + r - eps);
      return pair("a sphere sunk into a box face " + by, placed(box(s), f, Vec3::Zero()),
                  centred(sphere(r), random_frame(draw, f.at(centre)), Vec3::Zero()), ball_cap_volume(r, eps));
    }
    default: {
      const double r1 = draw.uniform(0.3, 0.7), r2 = draw.uniform(0.3, 0.7), d = r1 + r2 - eps;
      return pair("parallel cylinders " + by, placed(cylinder(r1, 2.0), f, Vec3::Zero()),
                  placed(cylinder(r2, 1.0), f, Vec3(d, 0, 0.5)), disk_lens_area(r1, r2, d) * 1.0);
    }
  }
}

StressCase nested(Draw& draw) {
  const Frame f = random_frame(draw);
  ShapeSpec inner = random_shape(draw, 0.6);
  const double reach = bounding_radius(inner);
  switch (draw.pick(3)) {
    case 0:
    case 1: {
      const bool in_sphere = draw.coin();
      const double size = reach + draw.uniform(0.05, 0.8);
      const ShapeSpec outer = in_sphere ? centred(sphere(size), f, Vec3::Zero())
                                        : centred(box(Vec3(2 * size, 2 * size, 2 * size)), f, Vec3::Zero());
      inner = centred(inner, random_frame(draw), draw.in_ball(size - reach));
      const std::string what = fmt::format("a {} inside a {}", to_string(inner.kind), to_string(outer.kind));
      return draw.coin() ? pair(what, outer, inner, closed_volume(inner))
                         : pair(what + " (inner first)", inner, outer, closed_volume(inner));
    }
    default: {
      const ShapeSpec other = random_shape(draw);
      const double apart = reach + bounding_radius(other) + draw.uniform(0.01, 0.5);
      return pair(fmt::format("a {} and a {} apart", to_string(inner.kind), to_string(other.kind)),
                  centred(inner, f, Vec3::Zero()), centred(other, random_frame(draw), apart * draw.unit_vector()), 0.0);
    }
  }
}

StressCase pole_seam(Draw& draw) {
  const Frame f = random_frame(draw);
  const double r = draw.uniform(0.5, 1.2);
  switch (draw.pick(6)) {
    case 0: {
      const double a = r * draw.uniform(0.1, 0.9);
      return pair("a cylinder through a sphere's poles", centred(sphere(r), f, Vec3::Zero()),
                  centred(cylinder(a, 2 * r + draw.uniform(0.2, 1)), f, Vec3::Zero()), ball_in_cylinder_volume(r, a));
    }
    case 1: {
      // The half-space y < 0 of the sphere's frame: its face holds the seam and both poles.
      const ShapeSpec half = placed(box(Vec3(4 * r, 2 * r, 4 * r)), f, Vec3(-2 * r, -2 * r, -2 * r));
      return pair("a box face through a sphere's seam and poles", centred(sphere(r), f, Vec3::Zero()), half,
                  *closed_volume(sphere(r)) / 2);
    }
    case 2: {
      const double h = r * draw.uniform(0.1, 1.9);
      return pair("a box holding a sphere's pole", centred(sphere(r), f, Vec3::Zero()),
                  placed(box(Vec3(3 * r, 3 * r, h + r)), f, Vec3(-1.5 * r, -1.5 * r, r - h)), ball_cap_volume(r, h));
    }
    case 3: {
      const double h = draw.uniform(1, 2);
      return pair("a box face through a cylinder's seam", placed(cylinder(r, h), f, Vec3::Zero()),
                  placed(box(Vec3(3 * r, 2 * r, h + 1)), f, Vec3(-1.5 * r, -2 * r, -0.5)), *closed_volume(cylinder(r, h)) / 2);
    }
    case 4: {
      const double minor = r * draw.uniform(0.1, 0.4);
      const bool equator = draw.coin();  // the tube's seam is the outer equator, in the plane z = 0
      const ShapeSpec half = equator ? placed(box(Vec3(6 * r, 6 * r, 2 * r)), f, Vec3(-3 * r, -3 * r, 0))
                                     : placed(box(Vec3(6 * r, 3 * r, 2 * r)), f, Vec3(-3 * r, -3 * r, -r));
      return pair(equator ? "a box face through a torus's equator (its tube seam)"
                          : "a box face through a torus's axis and seam",
                  placed(torus(r, minor), f, Vec3::Zero()), half, *closed_volume(torus(r, minor)) / 2);
    }
    default: {
      const Vec3 pole = f.at(Vec3(0, 0, draw.coin() ? r : -r));
      return pair("a box about a sphere's pole", centred(sphere(r), f, Vec3::Zero()),
                  centred(box(Vec3(draw.uniform(0.3, 1), draw.uniform(0.3, 1), draw.uniform(0.3, 1)) * r),
                          random_frame(draw), pole + draw.in_ball(0.1 * r)),
                  std::nullopt);
    }
  }
}

StressCase extreme(Draw& draw) {
  const Frame f = random_frame(draw);
  const double scale = draw.log_uniform(-3, 3);
  const auto scale_pair = [&](StressCase c, double factor) {
    c.first = scaled(c.first, factor);
    for (Step& s : c.steps) {
      s.tool = scaled(s.tool, factor);
      if (s.running_volume) *s.running_volume *= factor * factor * factor;
      if (s.intersection) *s.intersection *= factor * factor * factor;
    }
    c.what += fmt::format(", scaled by {:.3g}", factor);
    return c;
  };
  switch (draw.pick(4)) {
    case 0: return scale_pair(general(draw), scale);
    case 1: {
      const double r1 = draw.uniform(0.5, 1.2), r2 = draw.uniform(0.3, 1.2), d = draw.uniform(0.2, 0.9) * (r1 + r2);
      return scale_pair(pair("spheres overlapping", centred(sphere(r1), f, Vec3::Zero()),
                             centred(sphere(r2), random_frame(draw, f.at(Vec3(0, 0, d))), Vec3::Zero()),
                             ball_lens_volume(r1, r2, d)),
                        scale);
    }
    case 2: {
      const double t = draw.log_uniform(-3, -1);
      return pair(fmt::format("thin plates crossing, {:.2g} thick", t), centred(box(Vec3(1, 1, t)), f, Vec3::Zero()),
                  centred(box(Vec3(1, t, 1)), f, Vec3::Zero()), t * t * 1.0);
    }
    default: {
      const double a = draw.log_uniform(-3, -1.5), r = draw.uniform(0.5, 1.2);
      return pair(fmt::format("a needle of radius {:.2g} through a sphere's centre", a), centred(sphere(r), f, Vec3::Zero()),
                  centred(cylinder(a, 3 * r), random_frame(draw, f.o), Vec3::Zero()), ball_in_cylinder_volume(r, a));
    }
  }
}

Op random_carry(Draw& draw) {
  const int k = draw.pick(5);
  return k < 2 ? Op::kUnion : k < 4 ? Op::kDifference : Op::kIntersection;
}

// Ten boxes on a grid of quarter units in one frame (faces coincide often), with the volume
// of every step by cell counting; or ten primitives of all kinds, checked against OCCT.
StressCase repeated(Draw& draw) {
  StressCase c;
  const Frame f = random_frame(draw);
  if (draw.coin()) {
    c.what = "ten Booleans of boxes on a quarter-unit grid";
    const auto grid_box = [&] {
      AxisBox b;
      for (int k = 0; k < 3; ++k) {
        const int lo = draw.pick(6), hi = lo + 1 + draw.pick(5);
        b.lo[k] = 0.25 * lo;
        b.hi[k] = 0.25 * hi;
      }
      return b;
    };
    std::vector<AxisBox> boxes{grid_box()};
    std::vector<Op> ops;
    const auto inside_box = [](const AxisBox& b, const Vec3& p) {
      return (p.array() > b.lo.array()).all() && (p.array() < b.hi.array()).all();
    };
    // The running solid after the first n steps; an empty one restarts from the tool.
    const auto running = [&](std::size_t n, const Vec3& p) {
      bool in = inside_box(boxes[0], p);
      for (std::size_t k = 0; k < n; ++k) {
        const bool t = inside_box(boxes[k + 1], p);
        in = ops[k] == Op::kUnion ? (in || t) : ops[k] == Op::kIntersection ? (in && t) : (in && !t);
      }
      return in;
    };
    c.first = placed(box(boxes[0].hi - boxes[0].lo), f, boxes[0].lo);
    for (int step = 0; step < 10; ++step) {
      const AxisBox b = grid_box();
      boxes.push_back(b);
      const std::size_t n = ops.size();
      const double before = grid_volume(boxes, [&](const Vec3& p) { return running(n, p); });
      const double common = grid_volume(boxes, [&](const Vec3& p) { return running(n, p) && inside_box(b, p); });
      Op carry = random_carry(draw);
      // Keep the chain going: an empty result would end it.
      if (carry == Op::kIntersection && common <= 0.0) carry = Op::kUnion;
      if (carry == Op::kDifference && before - common <= 0.0) carry = Op::kUnion;
      ops.push_back(carry);
      c.steps.push_back({placed(box(b.hi - b.lo), f, b.lo), carry, before, common});
    }
    return c;
  }
  c.what = "ten Booleans of primitives of every kind";
  c.first = centred(random_shape(draw, 1.0, false), random_frame(draw), Vec3::Zero());
  for (int step = 0; step < 10; ++step) {
    c.steps.push_back({centred(random_shape(draw, 0.7, false), random_frame(draw), draw.in_ball(0.8)), random_carry(draw),
                       std::nullopt, std::nullopt});
  }
  return c;
}

}  // namespace

std::string_view to_string(Family f) { return kFamilyNames[static_cast<std::size_t>(f)]; }

std::optional<Family> family_from_string(std::string_view name) {
  for (std::size_t k = 0; k < kFamilyNames.size(); ++k) {
    if (kFamilyNames[k] == name) return static_cast<Family>(k);
  }
  return std::nullopt;
}

std::vector<Family> all_families() {
  std::vector<Family> out;
  for (int k = 0; k < kFamilyCount; ++k) out.push_back(static_cast<Family>(k));
  return out;
}

StressCase generate_case(std::uint64_t seed, int index, std::span<const Family> families) {
  if (index < 0) throw Error(ErrorCode::kInvalidArgument, fmt::format("stress case index {} is negative", index));
  const std::vector<Family> all = all_families();
  if (families.empty()) families = all;
  const Family family = families[static_cast<std::size_t>(index) % families.size()];
  Draw draw(seed, static_cast<std::uint64_t>(index));
  const double tol = 1e-7;
  StressCase c;
  switch (family) {
    case Family::kGeneral: c = general(draw); break;
    case Family::kPointContact: c = point_contact(draw); break;
    case Family::kCurveTangent: c = curve_tangent(draw); break;
    case Family::kCoincident: c = coincident(draw); break;
    case Family::kSharedEdge: c = shared_edge(draw); break;
    case Family::kNearCoincident: c = near_coincident(draw, tol); break;
    case Family::kTinyOverlap: c = tiny_overlap(draw); break;
    case Family::kNested: c = nested(draw); break;
    case Family::kPoleSeam: c = pole_seam(draw); break;
    case Family::kExtreme: c = extreme(draw); break;
    case Family::kRepeated: c = repeated(draw); break;
  }
  c.family = family;
  c.seed = seed;
  c.index = index;
  c.tolerance = tol;
  return c;
}

}  // namespace brep::stress
