// Where the exported wires of a face start (io_step/wire_starts): BRepCheck's nesting probe
// kept clear of the other wires' C0 breaks, with the least change.
#include "io_step/wire_starts.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "geom/circle.hpp"
#include "tests/support/analytic_surfaces.hpp"

namespace brep::io {
namespace {

using geom::Vec2;
using geom::Vec3;

const double kPi = std::acos(-1.0);

// The plane z = 0 over [-1, 1]^2 with u, v in [0, 1]: parameters are half the lengths.
geom::NurbsSurface unit_plane() { return test::plane_surface(Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)); }

// A full rational circle in the domain starting at angle `seam`, its quarter knots C0 breaks.
geom::NurbsCurve2 domain_circle(double radius, double seam, bool clockwise = false) {
  const Vec2 x(std::cos(seam), std::sin(seam)), y(-std::sin(seam), std::cos(seam));
  return geom::circle<2>(Vec2(0.5, 0.5), x, clockwise ? Vec2(-y) : y, radius);
}

WireTrims wire_of(const std::vector<const geom::NurbsCurve2*>& trims) {
  return WireTrims{trims, std::vector<std::vector<double>>(trims.size())};
}

Vec2 at_fraction(const geom::NurbsCurve2& c, double f) {
  return c.evaluate(c.first_param() + f * (c.last_param() - c.first_param()));
}

// The least distance from p to the circle's quarter points and to its seam.
double to_breaks(const Vec2& p, const geom::NurbsCurve2& c) {
  double out = INFINITY;
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) out = std::min(out, (p - at_fraction(c, f)).norm());
  return out;
}

TEST(WireStarts, ARingWhoseSeamsAreOnOneRayHasBothItsCirclesCutClearOfTheOthersKnots) {
  const geom::NurbsSurface plane = unit_plane();
  const geom::NurbsCurve2 outer = domain_circle(0.3 + 5e-7, 0.3), inner = domain_circle(0.3, 0.3, true);
  // Each circle's middle, where BRepCheck probes it, is 5e-7 from the other's half-way knot.
  ASSERT_LT(to_breaks(at_fraction(inner, 0.5), outer), 1e-6);
  ASSERT_LT(to_breaks(at_fraction(outer, 0.5), inner), 1e-6);
  const std::vector<WireStart> starts = wire_starts(plane, {wire_of({&outer}), wire_of({&inner})}, 1e-7);
  ASSERT_EQ(starts.size(), 2u);
  const geom::NurbsCurve2* circles[2] = {&outer, &inner};
  for (int w = 0; w < 2; ++w) {
    SCOPED_TRACE(w == 0 ? "outer" : "inner");
    EXPECT_EQ(starts[w].first, 0u);
    ASSERT_TRUE(starts[w].cut.has_value());
    EXPECT_GT(*starts[w].cut, 0.0);
    EXPECT_LT(*starts[w].cut, 1.0);
    // The first piece's middle, now probed, is clear of the other circle's knots and of its cut.
    const Vec2 probe = at_fraction(*circles[w], 0.5 * *starts[w].cut);
    const geom::NurbsCurve2& other = *circles[1 - w];
    EXPECT_GT(to_breaks(probe, other), kNestingProbeClearance);
    EXPECT_GT((probe - at_fraction(other, *starts[1 - w].cut)).norm(), kNestingProbeClearance);
  }
}

TEST(WireStarts, ARingWhoseSeamsAreARadianApartIsLeftAsItIs) {
  const geom::NurbsSurface plane = unit_plane();
  const geom::NurbsCurve2 outer = domain_circle(0.3 + 5e-7, 0.0), inner = domain_circle(0.3, 1.0, true);
  for (const WireStart& s : wire_starts(plane, {wire_of({&outer}), wire_of({&inner})}, 1e-7)) {
    EXPECT_EQ(s.first, 0u);
    EXPECT_FALSE(s.cut.has_value());
  }
}

TEST(WireStarts, AWireOfSeveralTrimsStartsAtAnotherTrimRatherThanBeingCut) {
  const geom::NurbsSurface plane = unit_plane();
  const geom::NurbsCurve2 outer = domain_circle(0.3 + 5e-7, 0.0);
  // The inner circle in three arcs from angle pi / 2: the first's middle (at pi) is next to the
  // outer circle's knot there; the second's, at 1.7 pi, is clear of its knots.
  const auto arc = [](double from, double to) {
    return geom::circle_arc<2>(Vec2(0.5, 0.5), Vec2(1, 0), Vec2(0, 1), 0.3, from, to);
  };
  const geom::NurbsCurve2 a = arc(0.5 * kPi, 1.5 * kPi), c = arc(1.5 * kPi, 1.9 * kPi), d = arc(1.9 * kPi, 2.5 * kPi);
  ASSERT_LT(to_breaks(at_fraction(a, 0.5), outer), 1e-6);
  const std::vector<WireStart> starts = wire_starts(plane, {wire_of({&outer}), wire_of({&a, &c, &d})}, 1e-7);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_FALSE(starts[1].cut.has_value());
  EXPECT_EQ(starts[1].first, 1u);  // c's middle, at 1.7 pi, is clear of the outer circle's knots
  EXPECT_GT(to_breaks(at_fraction(c, 0.5), outer), kNestingProbeClearance);
}

TEST(WireStarts, OneWireOrWiresFarApartNeedNothing) {
  const geom::NurbsSurface plane = unit_plane();
  const geom::NurbsCurve2 outer = domain_circle(0.4, 0.0), inner = domain_circle(0.1, 0.0, true);
  for (const WireStart& s : wire_starts(plane, {wire_of({&outer}), wire_of({&inner})}, 1e-7)) {
    EXPECT_EQ(s.first, 0u);
    EXPECT_FALSE(s.cut.has_value());
  }
  const std::vector<WireStart> alone = wire_starts(plane, {wire_of({&outer})}, 1e-7);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_FALSE(alone[0].cut.has_value());
}

}  // namespace
}  // namespace brep::io
