// User-defined trimming: closed curves drawn in a surface's domain, named islands and lakes,
// become its CSG tree whatever their orientation; the trimmed area is the closed form; bad
// drawings are refused with the curve named.
#include "brep/user_trimming.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/validity.hpp"
#include "geom/reparametrization.hpp"

namespace brep {
namespace {

using geom::Vec2;
using geom::Vec3;
constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-9;

// The plane z = 0 over [0, 2] x [0, 1], unit speed: domain areas are model areas.
geom::NurbsSurface plane() {
  return geom::NurbsSurface(1, 1, {0, 0, 2, 2}, {0, 0, 1, 1}, 2, 2,
                            {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)});
}

std::vector<Vec2> rectangle(double u0, double v0, double u1, double v1, bool ccw = true) {
  std::vector<Vec2> p{{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  if (!ccw) std::reverse(p.begin(), p.end());
  return p;
}

TEST(UserTrimming, IslandsAndLakesInAnyOrientationNestToTheClosedFormArea) {
  const std::vector<Vec2> frame = rectangle(0.1, 0.1, 1.9, 0.9, false);  // drawn clockwise
  const std::vector<Vec2> blob{{1.3, 0.3}, {1.7, 0.35}, {1.75, 0.7}, {1.4, 0.75}, {1.25, 0.5}};
  std::vector<UserTrimCurve> curves{
      {closed_polygon(frame), TrimRole::kIsland},
      {circle_curve(Vec2(0.5, 0.5), 0.3), TrimRole::kLake},
      {geom::reversed(circle_curve(Vec2(0.5, 0.5), 0.1)), TrimRole::kIsland},  // an island in the lake
      {closed_spline(blob), TrimRole::kLake},
  };
  const TrimmedPatch p = trim_surface(plane(), curves, kTol);
  ASSERT_EQ(p.region.size(), 4);
  const double blob_area = std::abs(TrimLoop({TrimSegment{closed_spline(blob), {}}}).signed_area());
  const double expected = 1.8 * 0.8 - kPi * 0.09 + kPi * 0.01 - blob_area;
  EXPECT_NEAR(p.region.area(), expected, 1e-12);
  EXPECT_NEAR(patch_area(p), expected, 1e-10);
  EXPECT_EQ(p.region.classify(Vec2(0.5, 0.5), kTol), Containment::kIn);    // the inner island
  EXPECT_EQ(p.region.classify(Vec2(0.5, 0.75), kTol), Containment::kOut);  // the lake
  EXPECT_EQ(p.region.classify(Vec2(1.5, 0.5), kTol), Containment::kOut);   // the spline lake
  EXPECT_EQ(p.region.classify(Vec2(1.0, 0.5), kTol), Containment::kIn);
  EXPECT_EQ(p.region.classify(Vec2(0.05, 0.5), kTol), Containment::kOut);  // outside the frame
  // As a one-face shell: linked, open only along its own loops.
  const Solid shell = single_face_shell(p, 1e-7);
  for (const Defect& d : check(shell)) EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << d.message;
}

// Found by cli_readers_fuzz: the self-crossing test's Newton step went NaN on a singular
// Hessian where two edges of this quadrilateral nearly touch, and a NaN knot lookup is
// undefined behaviour. The polygon is simple: its area is the shoelace formula's.
TEST(UserTrimming, AQuadrilateralWithNearlyTouchingEdgesTrimsToItsShoelaceArea) {
  const std::vector<Vec2> p{{0.1, 0.0}, {0.9, 0.64}, {0.55, 0.45}, {0.0, 0.55}};
  double shoelace = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % p.size()];
    shoelace += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  const TrimmedPatch t = trim_surface(plane(), {{closed_polygon(p), TrimRole::kIsland}}, kTol);
  EXPECT_NEAR(patch_area(t), std::abs(shoelace), 1e-12);
}

TEST(UserTrimming, BadDrawingsAreRefusedWithTheCurveNamed) {
  auto refused = [](const std::vector<UserTrimCurve>& curves, const std::string& words) {
    try {
      trim_surface(plane(), curves, kTol);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  const UserTrimCurve frame{closed_polygon(rectangle(0.1, 0.1, 1.9, 0.9)), TrimRole::kIsland};
  const geom::NurbsCurve2 open = geom::NurbsCurve2(1, {0, 0, 1, 2, 2}, {Vec2(0.2, 0.2), Vec2(0.8, 0.2), Vec2(0.8, 0.8)});
  refused({frame, {open, TrimRole::kLake}}, "trim curve 1 is not closed");
  const std::vector<Vec2> bowtie{{0.3, 0.3}, {0.7, 0.7}, {0.7, 0.3}, {0.3, 0.8}};
  refused({frame, {closed_polygon(bowtie), TrimRole::kLake}}, "trim curve 1 crosses itself");
  // A symmetric figure of eight: its lobes' areas cancel exactly, and that is said first.
  const std::vector<Vec2> eight{{0.3, 0.3}, {0.7, 0.7}, {0.7, 0.3}, {0.3, 0.7}};
  refused({frame, {closed_polygon(eight), TrimRole::kLake}}, "trim curve 1 encloses no area");
  refused({{circle_curve(Vec2(1.9, 0.5), 0.3), TrimRole::kIsland}}, "trim curve 0 leaves the surface's domain");
  refused({frame, {circle_curve(Vec2(0.5, 0.5), 0.2), TrimRole::kIsland}}, "island");  // island in an island
  refused({{circle_curve(Vec2(0.5, 0.5), 0.2), TrimRole::kLake}}, "lake");           // a lake with no island
  refused({frame, {circle_curve(Vec2(0.5, 0.5), 0.2), TrimRole::kLake}, {circle_curve(Vec2(0.7, 0.5), 0.2), TrimRole::kLake}},
          "cross");
  const std::vector<Vec2> flat{{0.2, 0.2}, {0.4, 0.2}, {0.6, 0.2}};
  refused({frame, {closed_polygon(flat), TrimRole::kLake}}, "encloses no area");
  refused({}, "no curves");
  EXPECT_THROW(circle_curve(Vec2(0, 0), -1.0), Error);
  EXPECT_THROW(closed_polygon(std::vector<Vec2>{{0, 0}, {1, 0}}), Error);
}

}  // namespace
}  // namespace brep
