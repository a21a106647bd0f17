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

// A solid of several shells has one outer shell and voids: a box holding a ball-shaped void is
// valid; the ball facing out is a second outer shell (a second solid), and so is a box beside it.
TEST(Validity, ASolidHasOneOuterShellAndTheRestVoids) {
  const Solid box = make_box(Vec3(2, 2, 2));
  const Solid ball = make_sphere(0.5, Placement{Vec3(1, 1, 1)});
  const Solid beside = make_box(Vec3(1, 1, 1), Placement{Vec3(3, 0, 0)});
  const auto joined = [](const Solid& a, const Solid& b, bool b_inside_out) {
    std::vector<TrimmedPatch> patches = a.patches();
    for (TrimmedPatch p : b.patches()) {
      if (b_inside_out) p.reversed = !p.reversed;
      patches.push_back(std::move(p));
    }
    return link_by_geometry(std::move(patches), 1e-7);
  };
  EXPECT_TRUE(check(joined(box, ball, true)).empty());
  for (const Solid& two : {joined(box, ball, false), joined(box, beside, false)}) {
    const auto defects = check(two);
    ASSERT_EQ(defects.size(), 1u);
    EXPECT_EQ(defects[0].kind, DefectKind::kMisnestedShells);
    EXPECT_NE(defects[0].message.find("2 of its 2 shells"), std::string::npos) << defects[0].message;
  }
  const auto voids = check(joined(joined(box, ball, true), beside, false));
  EXPECT_EQ(count(voids, DefectKind::kMisnestedShells), 1);
  // Both inside out: no outer shell at all.
  std::vector<TrimmedPatch> inverted = box.patches();
  for (TrimmedPatch& p : inverted) p.reversed = !p.reversed;
  const auto none = check(joined(link_by_geometry(std::move(inverted), 1e-7), ball, true));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_NE(none[0].message.find("all are voids"), std::string::npos) << none[0].message;
}

}  // namespace
}  // namespace brep
