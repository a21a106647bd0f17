// Hierarchical spline surfaces and user-trimmed faces exported to STEP and IGES: OCCT finds the
// shells valid, open only along the domain's sides (or the drawn loops), and reading the file
// back gives the same faces and area.
#include <cmath>

#include <gtest/gtest.h>

#include "brep/mass_properties.hpp"
#include "brep/user_trimming.hpp"
#include "hss/hierarchical_surface.hpp"
#include "hss/trimmed_levels.hpp"
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"

namespace brep {
namespace {

using geom::Vec2;
using geom::Vec3;

double shell_area(const Solid& s) {
  double a = 0.0;
  for (const TrimmedPatch& p : s.patches()) a += patch_area(p);
  return a;
}

// A bicubic dome on [0, 4] x [0, 2] with three levels of edits; no rectangle touches the sides.
hss::HierarchicalSurface edited_dome() {
  std::vector<Vec3> points;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 5; ++j) points.emplace_back(i * 4.0 / 6, j * 2.0 / 4, 0.3 * std::sin(i * 0.5) * std::sin(j * 0.7));
  }
  hss::HierarchicalSurface h(geom::NurbsSurface(3, 3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 0, 0, 0, 1, 2, 2, 2, 2}, 7, 5, points));
  const int a = h.refine(0, {0.5, 2.5, 0.4, 1.6});
  const int b = h.refine(a, {1.0, 2.0, 0.6, 1.4});
  const int c = h.refine(b, {1.3, 1.7, 0.8, 1.2});
  for (int p : {a, b, c}) {
    const hss::ControlRange m = h.movable(p);
    h.move_control_point(p, (m.i0 + m.i1) / 2, (m.j0 + m.j1) / 2, Vec3(0, 0, 0.2));
  }
  return h;
}

TEST(HssExport, StepAndIgesAreValidForOcctAndReadBack) {
  const Model m = hss::to_model(edited_dome());
  const Solid& shell = m.open_shells.front();
  for (const std::string ext : {".step", ".iges"}) {
    const std::string path = ::testing::TempDir() + "/hss" + ext;
    io::export_model(path, m);
    const io::OracleCheck c = io::oracle_check_file(path);
    EXPECT_TRUE(c.valid) << ext;
    for (const std::string& p : c.problems) ADD_FAILURE() << ext << ": " << p;
    EXPECT_EQ(c.faces, 4) << ext;
    EXPECT_EQ(c.free_edges, 4) << ext;  // the base domain's four sides
    const Model back = io::import_model(path);
    ASSERT_EQ(back.open_shells.size(), 1u) << ext;
    EXPECT_EQ(back.open_shells[0].patches().size(), shell.patches().size()) << ext;
    EXPECT_NEAR(shell_area(back.open_shells[0]) / shell_area(shell), 1.0, 1e-9) << ext;
  }
}

TEST(HssExport, UserTrimmedFaceIsValidForOcct) {
  const geom::NurbsSurface plane(1, 1, {0, 0, 2, 2}, {0, 0, 1, 1}, 2, 2,
                                 {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)});
  const std::vector<Vec2> frame{{0.1, 0.1}, {1.9, 0.1}, {1.9, 0.9}, {0.1, 0.9}};
  const std::vector<Vec2> blob{{1.3, 0.3}, {1.7, 0.35}, {1.75, 0.7}, {1.4, 0.75}, {1.25, 0.5}};
  const TrimmedPatch p = trim_surface(plane,
                                      {{closed_polygon(frame), TrimRole::kIsland},
                                       {circle_curve(Vec2(0.5, 0.5), 0.3), TrimRole::kLake},
                                       {closed_spline(blob), TrimRole::kLake}},
                                      1e-9);
  Model m;
  m.open_shells.push_back(single_face_shell(p, m.tolerance));
  const std::string path = ::testing::TempDir() + "/user_trimmed.step";
  io::export_model(path, m);
  const io::OracleCheck c = io::oracle_check_file(path);
  EXPECT_TRUE(c.valid);
  for (const std::string& problem : c.problems) ADD_FAILURE() << problem;
  EXPECT_EQ(c.faces, 1);
  EXPECT_EQ(c.free_edges, 3);  // one edge per drawn curve (the polygon is one degree-1 curve)
  const Model back = io::import_model(path);
  ASSERT_EQ(back.open_shells.size(), 1u);
  EXPECT_NEAR(shell_area(back.open_shells[0]) / patch_area(p), 1.0, 1e-9);
}

}  // namespace
}  // namespace brep
