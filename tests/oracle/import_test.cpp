// Import of OCCT's sample data (Debian's occt-misc): every solid's volume and area against
// OCCT's on the original file, face counts, validity of the imported solids; and bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/text_format.hpp"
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

// Faces are converted in parallel: the model must not depend on how many threads did it (nor
// on the order they finished in). Compared through the text format, which writes every
// control point, knot, weight and EdgeId with all its digits.
TEST(SampleImport, ThreadCountDoesNotChangeTheModel) {
  for (const std::string name : {"occ/Bottom.brep", "step/screw.step", "iges/bearing.iges"}) {
    const std::string path = test::kSampleData + name;
    std::string text[2];
    for (int threads : {1, 2}) {
      io::ImportOptions options;
      options.threads = threads;
      std::ostringstream out;
      write_text(out, io::import_model(path, options));
      text[threads - 1] = out.str();
    }
    EXPECT_GT(text[0].size(), 1000u) << name;
    EXPECT_TRUE(text[0] == text[1]) << name << ": the model imported on two threads differs from one thread's";
  }
}

// Pcurves agree with their edge's 3D curve at the same parameter (within a few times the
// file's tolerance) wherever the import keeps the parameter, which is everywhere but the
// straight iso-lines of analytic faces. occ/bottle.brep's thread has ellipse pcurves on its
// cylinders under B-spline 3D curves: converted exactly, they were 0.74 off at the same
// parameter and the export's re-parametrisation by OCCT failed on them.
TEST(SampleImport, CurvedPcurvesAgreeWithTheirEdgesAtTheSameParameter) {
  test::SampleModel sample = test::load_sample("occ/bottle.brep");
  ASSERT_TRUE(sample.model) << sample.skip_reason;
  const Model& model = *sample.model;
  double worst = 0.0;
  int checked = 0;
  for (const Solid& solid : model.solids) {
    for (const Edge& edge : solid.edges()) {
      if (!edge.curve) continue;
      const double c0 = edge.curve->first_param(), c1 = edge.curve->last_param();
      for (const SegmentUse& u : edge.uses) {
        const TrimmedPatch& p = solid.patches()[static_cast<std::size_t>(u.patch)];
        const geom::NurbsCurve2& pc = p.region.loop(u.loop).segments()[static_cast<std::size_t>(u.segment)].curve;
        if (pc.degree() == 1) continue;
        double forward = 0.0, backward = 0.0;
        for (int k = 0; k <= 40; ++k) {
          const double s = k / 40.0;
          const geom::Vec2 uv = pc.evaluate(pc.first_param() + (pc.last_param() - pc.first_param()) * s);
          const geom::Vec3 q = p.surface.evaluate(uv.x(), uv.y());
          forward = std::max(forward, (q - edge.curve->evaluate(c0 + (c1 - c0) * s)).norm());
          backward = std::max(backward, (q - edge.curve->evaluate(c1 - (c1 - c0) * s)).norm());
        }
        worst = std::max(worst, std::min(forward, backward));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_LE(worst, 3.0 * model.tolerance);
}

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

// A face that cannot be converted (an unbounded plane) among good ones: an error naming
// the file, the face and its type; with skip_bad_faces, the others imported and the face
// reported, in face order whatever the thread count.
TEST(ImportErrors, ABadFaceIsNamedOrSkippedOnRequest) {
  const std::string path = ::testing::TempDir() + "/box_and_plane.brep";
  {
    TopoDS_Compound shape;
    BRep_Builder builder;
    builder.MakeCompound(shape);
    TopExp_Explorer f(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), TopAbs_FACE);
    for (int k = 0; k < 3; ++k, f.Next()) builder.Add(shape, f.Current());
    builder.Add(shape, BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, 5), gp_Dir(0, 0, 1))).Face());
    for (; f.More(); f.Next()) builder.Add(shape, f.Current());
    ASSERT_TRUE(BRepTools::Write(shape, path.c_str()));
  }
  for (int threads : {1, 2}) {
    io::ImportOptions options;
    options.threads = threads;
    try {
      io::import_model(path, options);
      ADD_FAILURE() << "no error for the unbounded face";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("face 3 (plane)"), std::string::npos) << what;
      EXPECT_NE(what.find("infinite surface"), std::string::npos) << what;
    }
    options.skip_bad_faces = true;
    io::ImportReport report;
    const Model model = io::import_model(path, options, &report);
    ASSERT_EQ(model.open_shells.size(), 1u);
    EXPECT_EQ(model.open_shells[0].patches().size(), 6u);
    ASSERT_EQ(report.skipped_faces.size(), 1u);
    EXPECT_NE(report.skipped_faces[0].find("face 3 (plane)"), std::string::npos) << report.skipped_faces[0];
  }
}

}  // namespace
}  // namespace brep
