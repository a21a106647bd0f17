// Linking patches into a solid by their segments' 3D images (link_by_geometry): twins found
// whatever order the patches come in, also where more than two faces meet along one edge.

#include <algorithm>

#include <gtest/gtest.h>

#include "brep/primitives.hpp"
#include "brep/shell_components.hpp"
#include "brep/validity.hpp"

namespace brep {
namespace {

using geom::Vec3;

// Two unit cubes sharing the edge x = y = 1: its four faces are twinned within each cube, in
// every order of the patches (a first-come pairing twins faces of different cubes for some).
TEST(EdgeLinking, FourFacesAlongAnEdgeAreTwinnedWithinEachSolid) {
  const Solid a = make_box(Vec3(1, 1, 1)), b = make_box(Vec3(1, 1, 1), Placement{Vec3(1, 1, 0)});
  std::vector<TrimmedPatch> all = a.patches();
  all.insert(all.end(), b.patches().begin(), b.patches().end());
  std::vector<int> order(all.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  int orders = 0;
  do {
    std::vector<TrimmedPatch> patches;
    for (const int k : order) patches.push_back(all[static_cast<std::size_t>(k)]);
    const Solid linked = link_by_geometry(std::move(patches), 1e-7);
    SCOPED_TRACE(testing::Message() << "order " << orders);
    // Linked right, and two outer shells in one Solid: the check's one complaint is that they
    // are two solids.
    const std::vector<Defect> defects = check(linked);
    ASSERT_EQ(defects.size(), 1u);
    EXPECT_EQ(defects[0].kind, DefectKind::kMisnestedShells) << defects[0].message;
    for (const Edge& e : linked.edges()) EXPECT_EQ(e.uses.size(), 2u);
    const auto shells = shell_components(linked);
    ASSERT_EQ(shells.size(), 2u);
    for (const std::vector<int>& shell : shells) {
      ASSERT_EQ(shell.size(), 6u);
      const bool first = order[static_cast<std::size_t>(shell[0])] < 6;
      for (const int p : shell) EXPECT_EQ(order[static_cast<std::size_t>(p)] < 6, first);
    }
    ++orders;
    std::rotate(order.begin(), order.begin() + 5, order.end());  // a cycle through mixed orders
    std::swap(order[1], order[8]);
  } while (orders < 24);
}

}  // namespace
}  // namespace brep
