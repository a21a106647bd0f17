// Import of OCCT's sample data (Debian's occt-misc): every solid's volume and area against
// OCCT's on the original file, face counts, validity of the imported solids; and bad input.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/validity.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"
#include "tests/oracle/samples.hpp"

namespace brep {
namespace {

class SampleImport : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleImport, VolumesAreasAndFaceCountsAgreeWithOcctAndSolidsAreValid) {
  const std::string name = GetParam();
  if (test::known_bad_samples().count(name)) GTEST_SKIP() << "known: " << test::known_bad_samples().at(name);
  const std::string path = test::kSampleData + name;
  std::vector<io::OracleSolid> oracle;
  try {
    oracle = io::oracle_solids(path);
  } catch (const Error& e) {
    GTEST_SKIP() << "OCCT cannot read it either: " << e.what();
  }
  Model model;
  try {
    model = io::import_model(path);
  } catch (const Error& e) {
    // Files without faces (a lone edge) are refused with a message naming the file.
    EXPECT_TRUE(oracle.empty()) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return;
  }
  ASSERT_EQ(model.solids.size(), oracle.size());
  const Tolerance tol{model.tolerance};
  for (std::size_t i = 0; i < oracle.size(); ++i) {
    const Solid& s = model.solids[i];
    EXPECT_EQ(static_cast<int>(s.patches().size()), oracle[i].faces) << name << " solid " << i;
    const MassProperties m = mass_properties(s);
    EXPECT_NEAR(m.volume / oracle[i].volume, 1.0, 1e-6) << name << " solid " << i;
    EXPECT_NEAR(m.area / oracle[i].area, 1.0, 1e-6) << name << " solid " << i;
    for (const Defect& d : check(s, tol)) ADD_FAILURE() << name << " solid " << i << ": " << d.message;
  }
}

INSTANTIATE_TEST_SUITE_P(OcctSamples, SampleImport, ::testing::ValuesIn(test::sample_files()),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

TEST(SampleImport, TheSamplesAreThere) { EXPECT_GE(test::sample_files().size(), 20u) << "install occt-misc (scripts/setup.sh)"; }

void expect_import_error(const std::string& path, const std::string& fragment) {
  try {
    io::import_model(path);
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// Found by fuzz/step_import_fuzz: a STEP file with a syntax error in an edge loop reached OCCT's
// translator as null edges, and it dereferenced them (a segfault). Refused at loading now.
TEST(ImportErrors, AStepFileThatDoesNotParseIsRefusedBeforeTranslation) {
  expect_import_error(std::string(BREP_ORACLE_DATA) + "/syntax_error.step", "cannot be read: Undefined Parsing");
}

TEST(ImportErrors, MissingEmptyTruncatedAndGarbageFiles) {
  const std::string dir = ::testing::TempDir();
  expect_import_error(dir + "/missing.step", "no such file");
  std::ofstream(dir + "/empty.step").close();
  expect_import_error(dir + "/empty.step", "the file is empty");
  std::ofstream(dir + "/garbage.step") << "this is not STEP\n";
  expect_import_error(dir + "/garbage.step", "not a readable STEP file");
  std::ofstream(dir + "/garbage.igs") << "this is not IGES either\n";
  expect_import_error(dir + "/garbage.igs", "IGES");
  std::ofstream(dir + "/garbage.brep") << "DBRep_DrawableShape\nnonsense\n";
  expect_import_error(dir + "/garbage.brep", "BREP");
  {
    std::ifstream in(test::kSampleData + "step/screw.step");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir + "/truncated.step") << text.substr(0, text.size() / 3);
  }
  expect_import_error(dir + "/truncated.step", "STEP");
  expect_import_error(dir + "/model.obj", "not a STEP, IGES or BREP extension");
}

TEST(ImportErrors, AStepFileWithoutShapes) {
  const std::string path = ::testing::TempDir() + "/noshape.step";
  std::ofstream(path) << "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
                         "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n";
  expect_import_error(path, "no shape");
}

}  // namespace
}  // namespace brep
