// Deliberately broken solids are reported with the right defects, in the right places.
#include "brep/validity.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "brep/primitives.hpp"

namespace brep {
namespace {

using geom::Vec3;

int count(const std::vector<Defect>& defects, DefectKind kind) {
  return static_cast<int>(std::count_if(defects.begin(), defects.end(), [&](const Defect& d) { return d.kind == kind; }));
}

TEST(Validity, ABoxWithAFaceRemovedIsOpenAlongFourEdges) {
  const Solid box = make_box(Vec3(1, 2, 3));
  std::vector<TrimmedPatch> patches(box.patches().begin() + 1, box.patches().end());
  // The edges still name the removed face's segments; rebuild from the remaining patches.
  const Solid open(patches, box.edges());
  const auto defects = check(open);
  EXPECT_EQ(count(defects, DefectKind::kUnmatchedEdge), 4);
  EXPECT_EQ(static_cast<int>(defects.size()), 4);
  for (const Defect& d : defects) EXPECT_NE(d.message.find("has no twin"), std::string::npos) << d.message;
}

TEST(Validity, AReversedTrimLoopIsCaughtTwice) {
  const Solid box = make_box(Vec3(1, 2, 3));
  std::vector<TrimmedPatch> patches = box.patches();
  auto& node = patches[2].region.nodes()[0];
  node.loop = node.loop.reversed();
  const Solid broken(patches, box.edges());
  const auto defects = check(broken);
  // The loop is now clockwise at the top level, and its four edges run the same way as their
  // twins in the neighbouring faces.
  EXPECT_EQ(count(defects, DefectKind::kCrossingLoops), 1);
  EXPECT_EQ(count(defects, DefectKind::kInconsistentOrientation), 4);
  for (const Defect& d : defects) {
    if (d.kind == DefectKind::kCrossingLoops) {
      EXPECT_EQ(d.patch, 2);
    }
  }
}

TEST(Validity, AFlippedFaceAndAMovedFace) {
  const Solid box = make_box(Vec3(1, 1, 1));
  std::vector<TrimmedPatch> patches = box.patches();
  patches[0].reversed = true;
  EXPECT_EQ(count(check(Solid(patches, box.edges())), DefectKind::kInconsistentOrientation), 4);
  // A face displaced by 1e-3: its edges no longer meet their twins.
  patches = box.patches();
  const auto& s = patches[1].surface;
  std::vector<geom::Vec4> net = s.homogeneous_points();
  for (auto& h : net) h.head<3>() += Vec3(0, 0, 1e-3) * h[3];
  patches[1].surface = geom::NurbsSurface::from_homogeneous(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                                            s.count_u(), s.count_v(), net);
  const auto defects = check(Solid(patches, box.edges()));
  EXPECT_EQ(count(defects, DefectKind::kTwinsApart), 4);
  for (const Defect& d : defects) EXPECT_EQ(d.patch, 1) << d.message;
}

TEST(Validity, PrimitivesAreValid) {
  EXPECT_TRUE(check(make_sphere(1.0)).empty());
  EXPECT_TRUE(check(make_torus(3.0, 1.0)).empty());
  EXPECT_TRUE(check(make_blob(1.0, 0.3, 11)).empty());
}

}  // namespace
}  // namespace brep
