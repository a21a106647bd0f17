// The smooth connection exported to STEP: OCCT finds the shell of the two deformed faces and
// the connection surface valid, open only along the faces' outer loops, and reads it back.
#include <gtest/gtest.h>

#include "brep/text_format.hpp"
#include "connect/connect.hpp"
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"

namespace brep {
namespace {

const TrimmedPatch& only_face(const Model& m) { return m.open_shells.at(0).patches().at(0); }

TEST(ConnectExport, TheConnectedShellIsValidForOcct) {
  const std::string data = BREP_EXAMPLES_DATA;
  const Model lower = load_text(data + "/connect_lower.btx", 1e-7);
  const Model upper = load_text(data + "/connect_upper.btx", 1e-7);
  const TrimmedPatch& a = only_face(lower);
  const TrimmedPatch& b = only_face(upper);
  const connect::Connection c = connect::connect_faces(connect::base_face(a, 1, 8, "lower"), connect::base_face(b, 1, 8, "upper"));
  Model m;
  m.tolerance = 1e-6;
  m.open_shells.push_back(connect::connection_shell(c, a, 1, b, 1, m.tolerance));
  const std::string path = ::testing::TempDir() + "/connected.step";
  io::export_model(path, m);
  const io::OracleCheck check = io::oracle_check_file(path);
  EXPECT_TRUE(check.valid);
  for (const std::string& p : check.problems) ADD_FAILURE() << p;
  EXPECT_EQ(check.faces, 3);
  EXPECT_EQ(check.free_edges, 2);  // the two faces' outer frames
  const Model back = io::import_model(path);
  ASSERT_EQ(back.open_shells.size(), 1u);
  EXPECT_EQ(back.open_shells[0].patches().size(), 3u);
}

}  // namespace
}  // namespace brep
