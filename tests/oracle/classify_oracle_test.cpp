// The engine's point classification against OCCT's BRepClass3d_SolidClassifier on the same
// solids and points: primitives in several placements, OCCT's sample solids, and results of
// OCCT Booleans (a drilled box, a sphere with a cavity). Every point farther than 1e-6 from the
// boundary must get the same answer; points on faces, edges and vertices classify On.
#include <algorithm>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/primitives.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"
#include "pmc/classify.hpp"
#include "tests/oracle/samples.hpp"

namespace brep {
namespace {

using geom::Vec3;

constexpr double kFar = 1e-6;  // points nearer the boundary may differ between kernels

// Points per solid: OCCT takes 0.3-12 ms a point here, so CI runs a few hundred;
// BREP_ORACLE_POINTS=10000 runs the full comparison.
int points_per_solid(int fallback) {
  const char* env = std::getenv("BREP_ORACLE_POINTS");
  return env ? std::max(1, std::atoi(env)) : fallback;
}

// Random points in the solid's box (enlarged by 10%); compares with OCCT where both are sure.
// `far`: points nearer the boundary are not compared (kFar, or a sloppy model's own tolerance:
// within its gaps neither answer is wrong).
void expect_same_as_occt(const Solid& solid, const std::string& what, int fallback_count, double tol = 1e-7,
                         double far_from_boundary = kFar) {
  const int count = points_per_solid(fallback_count);
  geom::Box3 box;
  for (const TrimmedPatch& p : solid.patches()) {
    for (const geom::Vec4& h : p.surface.homogeneous_points()) box.extend(Vec3(h.head<3>() / h[3]));
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-0.05, 1.05);
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    points.push_back(box.min + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.extent()));
  }
  const pmc::SolidClassifier engine(solid, {tol});
  const pmc::SolidClassifier far(solid, {far_from_boundary});  // On here: too near the boundary to compare
  const std::vector<Containment> ours = engine.classify(points);
  const std::vector<Containment> near = far.classify(points);
  const std::vector<Containment> occt = io::oracle_classify(solid, tol, points);
  int compared = 0, inside = 0, differ = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (near[i] == Containment::kOn) continue;
    ++compared;
    inside += ours[i] == Containment::kIn;
    if (ours[i] != occt[i] && ++differ <= 5) {
      ADD_FAILURE() << what << ": point " << points[i].transpose() << " engine " << static_cast<int>(ours[i])
                    << " OCCT " << static_cast<int>(occt[i]);
    }
  }
  EXPECT_EQ(differ, 0) << what;
  EXPECT_GE(compared, count / 2) << what;  // thin parts of sloppy models leave fewer points far from the boundary
  EXPECT_GT(inside, 0) << what;
}

TEST(ClassifyOracle, PrimitivesInSeveralPlacements) {
  const Placement placements[] = {{}, {Vec3(0.3, -1.2, 2.0), Vec3(1, 2, 3), Vec3(0, 1, 0)},
                                  {Vec3(5, 5, 5), Vec3(0, 1, 0), Vec3(0, 0, 1)}};
  int k = 0;
  for (const Placement& at : placements) {
    const std::string where = " placement " + std::to_string(k++);
    expect_same_as_occt(make_box(Vec3(1, 2, 3), at), "box" + where, 300);
    expect_same_as_occt(make_sphere(1.5, at), "sphere" + where, 300);
    expect_same_as_occt(make_cylinder(0.7, 2.0, at), "cylinder" + where, 300);
    expect_same_as_occt(make_cone(1.0, 0.3, 2.0, at), "cone" + where, 300);
    expect_same_as_occt(make_torus(2.0, 0.5, at), "torus" + where, 300);
    expect_same_as_occt(make_blob(1.0, 0.2, 7, at), "blob" + where, 300);
  }
}

TEST(ClassifyOracle, OcctBooleanResults) {
  const Solid box = make_box(Vec3(2, 2, 2));
  const Solid drill = make_cylinder(0.5, 4.0, {Vec3(1, 1, -1)});
  const Model drilled = io::oracle_boolean(io::OracleOperation::kDifference, box, drill, 1e-7);
  ASSERT_EQ(drilled.solids.size(), 1u);
  expect_same_as_occt(drilled.solids[0], "drilled box", 4000);
  const Solid ball = make_sphere(2.0);
  const Solid cavity = make_sphere(1.0, {Vec3(0.2, 0.1, 0.0)});
  const Model hollow = io::oracle_boolean(io::OracleOperation::kDifference, ball, cavity, 1e-7);
  ASSERT_EQ(hollow.solids.size(), 1u);
  expect_same_as_occt(hollow.solids[0], "sphere with a cavity", 4000);
}

class SampleClassification : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleClassification, SameAsOcctAwayFromTheBoundary) {
  const std::string name = GetParam();
  test::SampleModel sample = test::load_sample(name);
  if (!sample.model) GTEST_SKIP() << sample.skip_reason;
  Model& m = *sample.model;
  if (m.solids.empty()) GTEST_SKIP() << "no closed solid";
  constexpr std::size_t kSolidsPerFile = 3;
  for (std::size_t i = 0; i < m.solids.size() && i < kSolidsPerFile; ++i) {
    expect_same_as_occt(m.solids[i], name + " solid " + std::to_string(i), 150, 1e-7, std::max(kFar, m.tolerance));
  }
}

INSTANTIATE_TEST_SUITE_P(OcctSamples, SampleClassification, ::testing::ValuesIn(test::sample_files()),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

TEST(ClassifyOracle, PointsOnFacesEdgesAndVerticesAreOn) {
  const Placement at{Vec3(0.1, 0.2, 0.3), Vec3(1, 1, 0), Vec3(0, 0, 1)};
  const Solid solids[] = {make_box(Vec3(1, 2, 3), at), make_sphere(1.0, at), make_cylinder(1.0, 2.0, at),
                          make_cone(1.0, 0.0, 2.0, at), make_torus(2.0, 0.5, at), make_blob(1.0, 0.2, 5, at)};
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int solid_number = 0;
  for (const Solid& solid : solids) {
    const pmc::SolidClassifier c(solid);
    for (int i = 0; i < 100; ++i) {
      // A point on a patch, one on a trim segment (an edge) and a segment's end (a vertex).
      const TrimmedPatch& patch = solid.patch(i % static_cast<int>(solid.patches().size()));
      const double u = patch.surface.first_u() + unit(rng) * (patch.surface.last_u() - patch.surface.first_u());
      const double v = patch.surface.first_v() + unit(rng) * (patch.surface.last_v() - patch.surface.first_v());
      if (patch.region.classify(geom::Vec2(u, v), 1e-9) == Containment::kIn) {
        EXPECT_EQ(c.classify(patch.surface.evaluate(u, v)), Containment::kOn) << "solid " << solid_number;
      }
      const auto& segments = patch.region.loop(0).segments();
      const TrimSegment& seg = segments[static_cast<std::size_t>(i) % segments.size()];
      const double t = seg.curve.first_param() + unit(rng) * (seg.curve.last_param() - seg.curve.first_param());
      const geom::Vec2 uv = seg.curve.evaluate(t);
      EXPECT_EQ(c.classify(patch.surface.evaluate(uv.x(), uv.y())), Containment::kOn) << "solid " << solid_number;
      EXPECT_EQ(c.classify(patch.surface.evaluate(seg.start().x(), seg.start().y())), Containment::kOn)
          << "solid " << solid_number;
    }
    ++solid_number;
  }
}

}  // namespace
}  // namespace brep
