#include "geom/bezier_patch.hpp"

#include <gtest/gtest.h>

#include "geom/revolution.hpp"
#include "geom/splitting.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

TEST(BezierPatch, SubdivisionIsExactAndShrinksTheBoxes) {
  const NurbsSurface sphere = sphere_surface(Vec3(0, 0, 0), 1.0);
  for (const BezierPatch& p : bezier_patches(sphere)) {
    const double um = 0.5 * (p.u0() + p.u1());
    const auto [a, b] = p.split(Direction::kU, um);
    const auto [c, d] = a.split(Direction::kV, 0.3 * a.v0() + 0.7 * a.v1());
    for (const BezierPatch* q : {&b, &c, &d}) {
      for (int i = 0; i <= 4; ++i) {
        for (int j = 0; j <= 4; ++j) {
          const double u = q->u0() + (q->u1() - q->u0()) * i / 4.0;
          const double v = q->v0() + (q->v1() - q->v0()) * j / 4.0;
          EXPECT_NEAR((q->evaluate(u, v) - sphere.evaluate(u, v)).norm(), 0.0, 1e-15);
          EXPECT_TRUE(q->control_box().contains(q->evaluate(u, v), 1e-15));
        }
      }
      EXPECT_LE(q->control_box().diagonal(), p.control_box().diagonal() + 1e-15);
    }
  }
}

TEST(BezierPatch, FlatnessIsZeroForBilinearAndShrinksQuadraticallyUnderSubdivision) {
  // A bilinear patch degree-raised to bicubic by sampling: flat in the bilinear sense.
  std::vector<Vec4> net;
  const Vec3 c00(0, 0, 0), c10(1, 0, 0.2), c01(0, 1, -0.3), c11(1, 1, 1);
  for (int i = 0; i <= 3; ++i) {
    for (int j = 0; j <= 3; ++j) {
      const double s = i / 3.0, t = j / 3.0;
      const Vec3 q = (1 - s) * ((1 - t) * c00 + t * c01) + s * ((1 - t) * c10 + t * c11);
      net.emplace_back(q.x(), q.y(), q.z(), 1.0);
    }
  }
  EXPECT_NEAR(BezierPatch(3, 3, net, 0, 1, 0, 1).flatness(), 0.0, 1e-15);
  test::Rng rng(1);
  const NurbsSurface s = test::random_surface(rng, 3, 3, 4, 4, false);
  BezierPatch p = bezier_patches(s).front();
  double previous = p.flatness();
  for (int level = 0; level < 6; ++level) {
    p = p.split(Direction::kU, 0.5 * (p.u0() + p.u1())).first;
    p = p.split(Direction::kV, 0.5 * (p.v0() + p.v1())).first;
    const double now = p.flatness();
    EXPECT_LT(now, 0.3 * previous) << "level " << level;  // ~1/4 per halving in both directions
    previous = now;
  }
}

}  // namespace
}  // namespace brep::geom
