// Patch areas over trimmed regions: the Green's-theorem quadrature follows curved trims and
// sub-rectangles of the domain.
#include "brep/mass_properties.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "brep/primitives.hpp"
#include "geom/circle.hpp"
#include "geom/line_segment.hpp"
#include "geom/revolution.hpp"

namespace brep {
namespace {

using geom::Vec2;
using geom::Vec3;
constexpr double kPi = std::numbers::pi;

TrimLoop rectangle(double u0, double u1, double v0, double v1) {
  return TrimLoop({{geom::line_segment<2>(Vec2(u0, v0), Vec2(u1, v0)), {}},
                   {geom::line_segment<2>(Vec2(u1, v0), Vec2(u1, v1)), {}},
                   {geom::line_segment<2>(Vec2(u1, v1), Vec2(u0, v1)), {}},
                   {geom::line_segment<2>(Vec2(u0, v1), Vec2(u0, v0)), {}}});
}

TEST(MassProperties, PlaneWithCircularLakes) {
  // A 4 x 3 plane tilted in space with two round holes.
  const Vec3 a = Vec3(1, 1, 0).normalized(), b = Vec3(0, 0, 1);
  const geom::NurbsSurface plane(1, 1, {0, 0, 4, 4}, {0, 0, 3, 3}, 2, 2,
                                 {Vec3(5, 5, 5), Vec3(5, 5, 5) + 3 * b, Vec3(5, 5, 5) + 4 * a, Vec3(5, 5, 5) + 4 * a + 3 * b});
  std::vector<TrimLoop> loops{rectangle(0, 4, 0, 3)};
  loops.emplace_back(std::vector<TrimSegment>{{geom::circle<2>(Vec2(1, 1.5), Vec2(1, 0), Vec2(0, 1), 0.5), {}}});
  loops.back() = loops.back().reversed();
  loops.emplace_back(std::vector<TrimSegment>{{geom::circle<2>(Vec2(3, 1.5), Vec2(0, 1), Vec2(-1, 0), 0.75), {}}});
  loops.back() = loops.back().reversed();
  const TrimmedPatch patch{plane, CsgTree2D::from_handedness(loops, 1e-9), false};
  EXPECT_NEAR(patch_area(patch) / (12 - kPi * (0.25 + 0.5625)), 1.0, 1e-13);
}

// S(u, v) = (u^2, v, 0) over [-1, 2] x [0, 1.5] folds over at u = 0 (Su vanishes, the normal
// turns over), as some imported faces do inside their domains (step/linkrods.step's 25 and 26):
// the area counts both sheets, 1.5 (1 + 4), where the signed integral would give 1.5 (4 - 1).
TEST(MassProperties, AFoldedSurfaceCountsBothSheets) {
  const geom::NurbsSurface folded(2, 1, {-1, -1, -1, 2, 2, 2}, {0, 0, 1.5, 1.5}, 3, 2,
                                  {Vec3(1, 0, 0), Vec3(1, 1.5, 0), Vec3(-2, 0, 0), Vec3(-2, 1.5, 0), Vec3(4, 0, 0),
                                   Vec3(4, 1.5, 0)});
  ASSERT_NEAR(folded.evaluate(0.3, 0.7).x(), 0.09, 1e-15);
  const TrimmedPatch patch{folded, CsgTree2D::from_handedness({rectangle(-1, 2, 0, 1.5)}, 1e-9), false};
  EXPECT_NEAR(patch_area(patch), 7.5, 1e-12);
  // A lake across the fold: [-0.5, 1] x [0.5, 1] removes 0.5 (0.25 + 1).
  std::vector<TrimLoop> loops{rectangle(-1, 2, 0, 1.5), rectangle(-0.5, 1, 0.5, 1).reversed()};
  const TrimmedPatch holed{folded, CsgTree2D::from_handedness(loops, 1e-9), false};
  EXPECT_NEAR(patch_area(holed), 7.5 - 0.625, 1e-12);
}

TEST(MassProperties, SphereOctantAndBandFromSubRectangles) {
  const double r = 1.25;
  const geom::NurbsSurface sphere = geom::sphere_surface(Vec3(0.3, 0.2, 0.1), r);
  // At the knots the parameters are the longitude and latitude.
  const TrimmedPatch octant{sphere, CsgTree2D::from_handedness({rectangle(0, kPi / 2, 0, kPi / 2)}, 1e-9), false};
  EXPECT_NEAR(patch_area(octant) / (4 * kPi * r * r / 8), 1.0, 1e-12);
  const TrimmedPatch band{sphere, CsgTree2D::from_handedness({rectangle(0, 2 * kPi, -kPi / 2, 0)}, 1e-9), false};
  EXPECT_NEAR(patch_area(band) / (2 * kPi * r * r), 1.0, 1e-12);
}

TEST(MassProperties, VolumeIsTranslationInvariantAndSignedByOrientation) {
  const Solid a = make_torus(2.0, 0.5);
  const Solid b = make_torus(2.0, 0.5, Placement{Vec3(1e3, -2e3, 5e2), Vec3(0.3, 0.4, 0.5), Vec3(1, 0, 0)});
  const MassProperties ma = mass_properties(a), mb = mass_properties(b);
  EXPECT_NEAR(mb.volume / ma.volume, 1.0, 1e-12);
  EXPECT_NEAR(mb.area / ma.area, 1.0, 1e-12);
  EXPECT_LE((mb.centroid - Vec3(1e3, -2e3, 5e2)).norm(), 1e-9);
  std::vector<TrimmedPatch> flipped = a.patches();
  for (TrimmedPatch& p : flipped) p.reversed = !p.reversed;
  EXPECT_NEAR(mass_properties(Solid(flipped, a.edges())).volume, -ma.volume, 1e-12 * ma.volume);
}

}  // namespace
}  // namespace brep
