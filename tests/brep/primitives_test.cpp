// Every primitive is valid and its volume, area and centroid match the closed forms, in
// several placements.
#include "brep/primitives.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/validity.hpp"
#include "geom/circle.hpp"
#include "geom/line_segment.hpp"

namespace brep {
namespace {

using geom::Vec2;
using geom::Vec3;
constexpr double kPi = std::numbers::pi;
constexpr double kRelative = 1e-12;

std::vector<Placement> placements() {
  return {Placement{},
          Placement{Vec3(1.5, -2.0, 0.25), Vec3(1, 2, 3), Vec3(0, 1, 0)},
          Placement{Vec3(-100, 40, 7), Vec3(-1, 0, 0.001), Vec3(0, 0, 1)}};
}

// The point of the local frame: origin + a x + b y + c z.
Vec3 local(const Placement& at, double a, double b, double c) {
  const Vec3 z = at.axis.normalized();
  const Vec3 x = (at.ref_direction - at.ref_direction.dot(z) * z).normalized();
  return at.origin + a * x + b * z.cross(x) + c * z;
}

void expect_valid(const Solid& s) {
  const auto defects = check(s);
  for (const Defect& d : defects) ADD_FAILURE() << d.message;
}

void expect_mass(const Solid& s, double volume, double area, const Vec3& centroid) {
  const MassProperties m = mass_properties(s);
  EXPECT_NEAR(m.volume / volume, 1.0, kRelative) << "volume " << m.volume << " expected " << volume;
  EXPECT_NEAR(m.area / area, 1.0, kRelative) << "area " << m.area << " expected " << area;
  const double scale = std::cbrt(volume) + centroid.norm();
  EXPECT_LE((m.centroid - centroid).norm(), kRelative * scale * 10) << m.centroid.transpose();
}

TEST(Primitives, Box) {
  for (const Placement& at : placements()) {
    const Solid s = make_box(Vec3(2, 3, 5), at);
    EXPECT_EQ(s.patches().size(), 6u);
    EXPECT_EQ(s.edges().size(), 12u);
    expect_valid(s);
    expect_mass(s, 30.0, 2 * (6 + 10 + 15), local(at, 1, 1.5, 2.5));
  }
}

TEST(Primitives, Sphere) {
  for (const Placement& at : placements()) {
    const double r = 1.7;
    const Solid s = make_sphere(r, at);
    expect_valid(s);
    expect_mass(s, 4.0 / 3.0 * kPi * r * r * r, 4 * kPi * r * r, at.origin);
    int degenerate = 0, seams = 0;
    for (const Edge& e : s.edges()) {
      degenerate += e.degenerate;
      seams += e.uses.size() == 2 && e.uses[0].patch == e.uses[1].patch;
    }
    EXPECT_EQ(degenerate, 2);
    EXPECT_EQ(seams, 1);
  }
}

TEST(Primitives, Cylinder) {
  for (const Placement& at : placements()) {
    const double r = 0.8, h = 2.5;
    const Solid s = make_cylinder(r, h, at);
    EXPECT_EQ(s.patches().size(), 3u);
    expect_valid(s);
    expect_mass(s, kPi * r * r * h, 2 * kPi * r * h + 2 * kPi * r * r, local(at, 0, 0, h / 2));
  }
}

TEST(Primitives, ConeAndTruncatedCone) {
  for (const Placement& at : placements()) {
    const double r0 = 1.2, r1 = 0.5, h = 2.0;
    const double slant = std::hypot(r0 - r1, h);
    const Solid t = make_cone(r0, r1, h, at);
    expect_valid(t);
    const double vt = kPi * h / 3 * (r0 * r0 + r0 * r1 + r1 * r1);
    const double zt = h * (r0 * r0 + 2 * r0 * r1 + 3 * r1 * r1) / (4 * (r0 * r0 + r0 * r1 + r1 * r1));
    expect_mass(t, vt, kPi * (r0 + r1) * slant + kPi * (r0 * r0 + r1 * r1), local(at, 0, 0, zt));
    const Solid c = make_cone(r0, 0.0, h, at);
    expect_valid(c);
    expect_mass(c, kPi * r0 * r0 * h / 3, kPi * r0 * std::hypot(r0, h) + kPi * r0 * r0, local(at, 0, 0, h / 4));
    const Solid inverted = make_cone(0.0, r1, h, at);
    expect_valid(inverted);
    expect_mass(inverted, kPi * r1 * r1 * h / 3, kPi * r1 * std::hypot(r1, h) + kPi * r1 * r1, local(at, 0, 0, 0.75 * h));
  }
}

TEST(Primitives, Torus) {
  for (const Placement& at : placements()) {
    const double R = 2.0, r = 0.6;
    const Solid s = make_torus(R, r, at);
    expect_valid(s);
    expect_mass(s, 2 * kPi * kPi * R * r * r, 4 * kPi * kPi * R * r, at.origin);
  }
}

TEST(Primitives, RevolvedProfileMakesASphereAndATorus) {
  // A semicircle from the south pole to the north pole: the sphere again, by revolution.
  const double r = 1.3;
  const auto meridian = geom::circle_arc<3>(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), r, -kPi / 2, kPi / 2);
  for (const Placement& at : placements()) {
    const Solid s = make_revolution(meridian, at);
    expect_valid(s);
    expect_mass(s, 4.0 / 3.0 * kPi * r * r * r, 4 * kPi * r * r, at.origin);
  }
  // A closed square profile clear of the axis: a washer, volume by Pappus.
  const std::vector<Vec3> corners{Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 1), Vec3(1, 0, 1)};
  std::vector<Vec3> pts{corners[0], corners[1], corners[2], corners[3], corners[0]};
  const geom::NurbsCurve3 square(1, {0, 0, 1, 2, 3, 4, 4}, pts);
  const Solid washer = make_revolution(square);
  expect_valid(washer);
  expect_mass(washer, kPi * (4 - 1) * 1, 2 * kPi * (2 + 1) * 1 + 2 * kPi * (4 - 1), Vec3(0, 0, 0.5));
  EXPECT_THROW(make_revolution(geom::line_segment<3>(Vec3(1, 0, 0), Vec3(1, 0, 1))), Error);
}

TEST(Primitives, PrismOfACurvedProfile) {
  // A D-shaped profile: a half disk of radius 1 closed by its diameter, clockwise on purpose.
  const auto arc = geom::circle_arc<2>(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), 1.0, 0.0, kPi);
  const auto chord = geom::line_segment<2>(Vec2(-1, 0), Vec2(1, 0));
  for (const Placement& at : placements()) {
    const Solid s = make_prism({arc, chord}, 3.0, at);
    expect_valid(s);
    const double area = kPi / 2;
    expect_mass(s, 3 * area, 2 * area + 3 * (kPi + 2), local(at, 0, 4 / (3 * kPi), 1.5));
  }
}

TEST(Primitives, BlobIsAValidFreeFormSolid) {
  const Solid s = make_blob(2.0, 0.2, 7);
  expect_valid(s);
  EXPECT_FALSE(s.patch(0).surface.is_rational());
  const MassProperties m = mass_properties(s);
  // Bounded by the radii of its control points, roughly a sphere's.
  EXPECT_GT(m.volume, 4.0 / 3.0 * kPi * std::pow(2.0 * 0.6, 3));
  EXPECT_LT(m.volume, 4.0 / 3.0 * kPi * std::pow(2.0 * 1.2, 3));
  // The same blob, moved: the same volume, the centroid moved with it.
  Placement moved{Vec3(5, 6, 7), Vec3(0, 0, 1), Vec3(1, 0, 0)};
  const MassProperties n = mass_properties(make_blob(2.0, 0.2, 7, moved));
  EXPECT_NEAR(n.volume / m.volume, 1.0, kRelative);
  EXPECT_LE((n.centroid - m.centroid - Vec3(5, 6, 7)).norm(), 1e-10);
}

TEST(Primitives, BadParametersAreRefusedByName) {
  try {
    make_sphere(-1.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sphere radius"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_box(Vec3(1, 0, 1)), Error);
  EXPECT_THROW(make_torus(1.0, 2.0), Error);
  EXPECT_THROW(make_cone(0.0, 0.0, 1.0), Error);
  EXPECT_THROW(make_cylinder(1.0, 1.0, Placement{Vec3::Zero(), Vec3(0, 0, 1), Vec3(0, 0, 2)}), Error);
}

}  // namespace
}  // namespace brep
