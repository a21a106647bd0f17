// The smooth connection exported to STEP: OCCT finds the shell of the two deformed faces and
// the connection surface valid, open only along the faces' outer loops, and reads it back.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "brep/text_format.hpp"
#include "connect/connect.hpp"
#include "geom/bounds.hpp"
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"

namespace brep {
namespace {

const TrimmedPatch& only_face(const Model& m) { return m.open_shells.at(0).patches().at(0); }

constexpr double kTolerance = 1e-6;

Model example_model(const std::string& name) { return load_text(std::string(BREP_EXAMPLES_DATA) + "/" + name, 1e-7); }

// The connected shell written to STEP: OCCT finds it valid, three faces open along two loops
// (`open`); the file read back.
Model exported_and_read_back(Solid shell, const std::string& name, const std::string& open) {
  Model m;
  m.tolerance = kTolerance;
  m.open_shells.push_back(std::move(shell));
  const std::string path = ::testing::TempDir() + "/" + name + ".step";
  io::export_model(path, m);
  const io::OracleCheck check = io::oracle_check_file(path);
  EXPECT_TRUE(check.valid) << name;
  for (const std::string& p : check.problems) ADD_FAILURE() << name << ": " << p;
  EXPECT_EQ(check.faces, 3) << name;
  EXPECT_EQ(check.free_edges, 2) << name << ": " << open;
  return io::import_model(path);
}

TEST(ConnectExport, TheConnectedShellIsValidForOcct) {
  const Model lower = example_model("connect_lower.btx");
  const Model upper = example_model("connect_upper.btx");
  const TrimmedPatch& a = only_face(lower);
  const TrimmedPatch& b = only_face(upper);
  const connect::Connection c = connect::connect_faces(connect::base_face(a, 1, 8, "lower"), connect::base_face(b, 1, 8, "upper"));
  const Model back = exported_and_read_back(connect::connection_shell(c, a, 1, b, 1, kTolerance), "connected",
                                            "the two faces' outer frames");
  ASSERT_EQ(back.open_shells.size(), 1u);
  EXPECT_EQ(back.open_shells[0].patches().size(), 3u);
}

TEST(ConnectExport, AConnectedTubeKeepsItsObliqueLowerEndAndIsValidForOcct) {
  // The tube's wall (examples/data/connect_tube.btx): its loop is both ends and the seam twice,
  // its lower end a polygon cut obliquely; the upper end, facing the sheet's hole, is connected.
  const Model tube = example_model("connect_tube.btx");
  const Model upper = example_model("connect_upper.btx");
  const TrimmedPatch& wall = only_face(tube);
  const TrimmedPatch& sheet = only_face(upper);
  const auto [a, b] = connect::facing(connect::ends_around(wall, 0, 8), {connect::base_face(sheet, 1, 8, "upper")});
  connect::ConnectOptions options;
  options.tension = {0.4, 0.4};
  const connect::Connection c = connect::connect_faces(a, b, options);
  const Model back = exported_and_read_back(connect::connection_shell(c, wall, 0, sheet, 1, kTolerance), "connected_tube",
                                            "the tube's oblique lower end and the sheet's outer frame");
  // The wall read back is kept down to its oblique end (v = 0.15 (1 - cos 2 pi f) a fraction f
  // around), not to the domain's end v = 0.
  ASSERT_EQ(back.open_shells.size(), 1u);
  const std::vector<TrimmedPatch>& faces = back.open_shells[0].patches();
  const auto lowest = std::min_element(faces.begin(), faces.end(), [](const TrimmedPatch& x, const TrimmedPatch& y) {
    return geom::control_box(x.surface).min.z() < geom::control_box(y.surface).min.z();
  });
  ASSERT_NE(lowest, faces.end());
  const geom::NurbsSurface& s = lowest->surface;
  for (const double f : {0.25, 0.5, 0.75}) {
    const double u = s.first_u() + f * (s.last_u() - s.first_u()), end = 0.15 * (1 - std::cos(2 * std::numbers::pi * f));
    EXPECT_EQ(lowest->region.classify(geom::Vec2(u, end + 0.05), 1e-9), Containment::kIn) << "f = " << f;
    EXPECT_EQ(lowest->region.classify(geom::Vec2(u, end - 0.05), 1e-9), Containment::kOut) << "f = " << f;
  }
}

}  // namespace
}  // namespace brep
