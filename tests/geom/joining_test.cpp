#include "geom/joining.hpp"

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "geom/splitting.hpp"
#include "tests/support/random_nurbs.hpp"

namespace brep::geom {
namespace {

TEST(Joining, SplitPiecesJoinBackIntoTheSameCurve) {
  test::Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const NurbsCurve3 c = test::random_curve<3>(rng, 3, 8, trial % 2 == 1);
    const double a = c.first_param(), b = c.last_param();
    const double u1 = a + 0.3 * (b - a), u2 = a + 0.7 * (b - a);
    const std::vector<NurbsCurve3> pieces{segment(c, a, u1), segment(c, u1, u2), segment(c, u2, b)};
    const NurbsCurve3 j = join<3>(pieces, 1e-12);
    EXPECT_EQ(j.degree(), 3);
    EXPECT_DOUBLE_EQ(j.first_param(), a);
    EXPECT_DOUBLE_EQ(j.last_param(), b);
    for (int k = 0; k <= 200; ++k) {
      const double u = a + (b - a) * k / 200.0;
      EXPECT_LE((j.evaluate(u) - c.evaluate(u)).norm(), 1e-12) << "trial " << trial << " u " << u;
    }
  }
}

TEST(Joining, LowerDegreesAreElevatedAndGapsRefused) {
  const NurbsCurve2 line(1, {0, 0, 1, 1}, {Vec2(0, 0), Vec2(1, 0)});
  const NurbsCurve2 cubic(3, {1, 1, 1, 1, 2, 2, 2, 2}, {Vec2(1, 0), Vec2(1.3, 0.5), Vec2(1.6, 0.5), Vec2(2, 0)});
  const std::vector<NurbsCurve2> both{line, cubic};
  const NurbsCurve2 j = join<2>(both, 1e-12);
  EXPECT_EQ(j.degree(), 3);
  EXPECT_LE((j.evaluate(0.5) - Vec2(0.5, 0)).norm(), 1e-14);
  EXPECT_LE((j.evaluate(1.5) - cubic.evaluate(1.5)).norm(), 1e-14);
  const NurbsCurve2 apart(1, {1, 1, 2, 2}, {Vec2(1, 1), Vec2(2, 1)});
  const std::vector<NurbsCurve2> gap{line, apart};
  EXPECT_THROW(join<2>(gap, 1e-9), Error);
}

}  // namespace
}  // namespace brep::geom
