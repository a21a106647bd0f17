// Where a solid's voids lie: inside its outer shell and apart from each other, or reported.
#include <string>

#include <gtest/gtest.h>

#include "brep/primitives.hpp"
#include "brep/validity.hpp"
#include "pmc/shell_placement.hpp"

namespace brep {
namespace {

using geom::Vec3;

// The patches of `outer` with those of each void turned inside out, linked as one solid.
Solid with_voids(const Solid& outer, const std::vector<Solid>& voids) {
  std::vector<TrimmedPatch> patches = outer.patches();
  for (const Solid& v : voids) {
    for (TrimmedPatch p : v.patches()) {
      p.reversed = !p.reversed;
      patches.push_back(std::move(p));
    }
  }
  return link_by_geometry(std::move(patches), 1e-7);
}

bool says(const std::vector<Defect>& defects, const std::string& words) {
  for (const Defect& d : defects) {
    if (d.kind == DefectKind::kMisnestedShells && d.message.find(words) != std::string::npos) return true;
  }
  return false;
}

TEST(ShellPlacement, VoidsInsideTheOuterShellAndApartAreValid) {
  const Solid box = make_box(Vec3(4, 2, 2));
  const Solid left = make_sphere(0.5, Placement{Vec3(1, 1, 1)}), right = make_sphere(0.5, Placement{Vec3(3, 1, 1)});
  const Solid cube = make_box(Vec3(0.5, 0.5, 0.5), Placement{Vec3(1.75, 0.75, 0.75)});
  const Solid holed = with_voids(box, {left, right, cube});
  EXPECT_TRUE(check(holed).empty());
  EXPECT_TRUE(pmc::void_placement_defects(holed).empty());
  EXPECT_TRUE(pmc::void_placement_defects(box).empty());  // one shell
}

// brep::check counts one outer shell and voids in all three, and finds nothing wrong.
TEST(ShellPlacement, AVoidOutsideAcrossOrInsideAnotherIsReported) {
  const Solid box = make_box(Vec3(2, 2, 2));
  const Solid away = make_sphere(0.5, Placement{Vec3(5, 1, 1)});
  const Solid across = make_sphere(0.5, Placement{Vec3(2, 1, 1)});  // half in, half out
  const Solid big = make_sphere(0.8, Placement{Vec3(1, 1, 1)}), small = make_sphere(0.2, Placement{Vec3(1, 1, 1)});
  const Solid outside = with_voids(box, {away});
  EXPECT_TRUE(check(outside).empty());
  const auto far = pmc::void_placement_defects(outside);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].patch, 6);  // the ball's first patch, after the box's six
  EXPECT_TRUE(says(far, "the void of patch 6 lies outside the outer shell (of patch 0)")) << far[0].message;

  const auto crossing = pmc::void_placement_defects(with_voids(box, {across}));
  EXPECT_TRUE(says(crossing, "crosses the outer shell")) << (crossing.empty() ? "none" : crossing[0].message);

  const Solid nested = with_voids(box, {big, small});
  EXPECT_TRUE(check(nested).empty());
  const auto inside = pmc::void_placement_defects(nested);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_TRUE(says(inside, "lies inside the void of patch")) << inside[0].message;
}

}  // namespace
}  // namespace brep
