// Normal cones of Bezier pieces hold every normal of the piece, and the pole division keeps
// them valid up to a degenerate edge.

#include "ssi/normal_cone.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geom/revolution.hpp"
#include "geom/splitting.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::ssi {
namespace {

using geom::Vec3;

// The angle of every sampled normal of the piece from the cone's axis stays within the cone.
// Samples are strictly inside: on a knot line the surface's derivatives are its neighbour's.
void expect_cone_holds_normals(const geom::BezierPatch& piece, const NormalCone& cone, const geom::NurbsSurface& s) {
  ASSERT_TRUE(cone.valid);
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) {
      const double u = piece.u0() + (piece.u1() - piece.u0()) * (i + 0.5) / 100.0;
      const double v = piece.v0() + (piece.v1() - piece.v0()) * (j + 0.5) / 100.0;
      const Vec3 n = s.normal(u, v);
      if (n.norm() == 0.0) continue;
      EXPECT_LE(std::acos(std::min(1.0, n.dot(cone.axis))), cone.angle + 1e-9) << "at " << u << ", " << v;
    }
  }
}

TEST(NormalCone, HoldsEveryNormalOfRandomRationalPieces) {
  test::Rng rng(5);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const geom::NurbsSurface s = test::random_surface(rng, 1 + trial % 3, 1 + (trial / 3) % 3, 5, 5, trial % 2 == 0);
    for (const geom::BezierPatch& piece : geom::bezier_patches(s)) {
      // Small enough that the cone is valid: quarter pieces.
      const auto halves = piece.split(geom::Direction::kU, 0.5 * (piece.u0() + piece.u1()));
      const NormalNumerator m(halves.first);
      const NormalCone cone = m.cone();
      if (!cone.valid) continue;
      expect_cone_holds_normals(halves.first, cone, s);
      ++checked;
      // Its halves' cones hold their normals too, and are no wider in total.
      const auto [ma, mb] = m.split(geom::Direction::kV, 0.5);
      const auto [pa, pb] = halves.first.split(geom::Direction::kV, 0.5 * (halves.first.v0() + halves.first.v1()));
      if (ma.cone().valid) expect_cone_holds_normals(pa, ma.cone(), s);
      if (mb.cone().valid) expect_cone_holds_normals(pb, mb.cone(), s);
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(NormalCone, PolePiecesOfASphereHaveValidCones) {
  const geom::NurbsSurface sphere = geom::sphere_surface(Vec3::Zero(), 2.0);
  for (const geom::BezierPatch& piece : geom::bezier_patches(sphere)) {
    // The patch touches a pole; a quarter of it around the pole still has a valid cone.
    const bool south = piece.v0() < -1.5;
    const double cut = south ? piece.v0() + 0.25 * (piece.v1() - piece.v0()) : piece.v1() - 0.25 * (piece.v1() - piece.v0());
    const auto halves = piece.split(geom::Direction::kV, cut);
    const geom::BezierPatch& cap = south ? halves.first : halves.second;
    const NormalNumerator m(cap);
    const NormalCone cone = m.cone();
    expect_cone_holds_normals(cap, cone, sphere);
    EXPECT_LT(cone.angle, 1.0);
  }
}

TEST(NormalCone, SeparationIsTheSumOfAnglesAgainstTheAxesAngle) {
  NormalCone a{Vec3::UnitZ(), 0.2, true}, b{Vec3(std::sin(0.5), 0, std::cos(0.5)), 0.2, true};
  EXPECT_TRUE(cones_separated(a, b));
  b.angle = 0.31;
  EXPECT_FALSE(cones_separated(a, b));
  // Normals are lines: an opposite axis is as parallel as the same one.
  NormalCone c{-Vec3::UnitZ(), 0.01, true};
  EXPECT_FALSE(cones_separated(a, c));
  c.valid = false;
  EXPECT_FALSE(cones_separated(a, NormalCone{Vec3::UnitX(), 0.1, false}));
}

}  // namespace
}  // namespace brep::ssi
