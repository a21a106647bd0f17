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
// translator as null edges, and it dereferenced them (a segfault). The syntax check refuses it
// before OCCT parses it; with that line mended, the entities that do not load are refused before
// translation.
TEST(ImportErrors, AStepFileThatDoesNotParseIsRefusedBeforeTranslation) {
  const std::string path = std::string(BREP_ORACLE_DATA) + "/syntax_error.step";
  expect_import_error(path, "not a readable STEP file: line 1454: expected '(' after an entity name");
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  const std::string bad = "#1036 = CAR72243,-33.64357));";
  const std::size_t at = text.find(bad);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, bad.size(), "#1036 = CARTESIAN_POINT('',(2.5,-17.0));");
  const std::string mended = ::testing::TempDir() + "/syntax_mended.step";
  std::ofstream(mended, std::ios::binary) << text;
  expect_import_error(mended, "the STEP file cannot be read: Ident defined SEVERAL TIMES");
}

// Found by fuzz/step_import_fuzz: OCCT's parser took an empty element of a list nested three
// deep for an entity and dereferenced it (a segfault). Each breach of the exchange structure is
// refused before OCCT parses the file, naming the line.
TEST(ImportErrors, StepSyntaxErrorsAreRefusedBeforeOcctParses) {
  const std::string dir = ::testing::TempDir();
  const auto refused = [&](const std::string& name, const std::string& data, const std::string& fragment) {
    const std::string path = dir + "/syntax_" + name + ".step";
    std::ofstream(path, std::ios::binary) << "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" << data;
    expect_import_error(path, "not a readable STEP file: " + fragment);
  };
  refused("empty_nested", "#1=N(((,())));\n", "line 5: expected a parameter");
  refused("missing_parameter", "#1=CARTESIAN_POINT('',(1.,,3.));\n", "line 5: a missing parameter after ','");
  refused("trailing", "#1=CARTESIAN_POINT('',(1.,2.,));\n", "line 5: a missing parameter after ','");
  refused("no_comma", "#1=CARTESIAN_POINT('' (1.,2.,3.));\n", "line 5: expected ',' or ')'");
  refused("string", "#1=CARTESIAN_POINT('open,(1.,2.,3.));\n", "line 5: a string that is never closed");
  refused("comment", "/* about\n#1=CARTESIAN_POINT('',(1.,2.,3.));\n", "line 5: a comment that is never closed");
  refused("nul", std::string("#1=CARTESIAN_POINT('',(1.,\0,3.));\n", 33), "line 5: unexpected byte 0x00");
  refused("no_semicolon", "#1=CARTESIAN_POINT('',(1.,2.,3.))\n#2=DIRECTION('',(0.,0.,1.));\n",
          "line 6: expected ';' after an instance");
  refused("complex", "#1=();\n", "line 5: an empty complex instance");
  refused("exponent", "#1=CARTESIAN_POINT('',(1.E,2.,3.));\n", "line 5: an exponent without digits");
  refused("ends", "#1=CARTESIAN_POINT('',(1.,2.,", "line 5: the file ends inside a statement");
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

// Found by fuzz/step_import_fuzz: bytes that were not 80-column IGES records (NUL bytes, long
// lines) crashed OCCT's IGES reader (a segfault in IGESFile_Read). The layout is checked first,
// and the error names the line.
TEST(ImportErrors, BytesThatAreNotIgesRecordsAreRefusedBeforeOcctReadsThem) {
  const std::string dir = ::testing::TempDir();
  std::string sample;
  {
    std::ifstream in(test::kSampleData + "iges/bearing.iges", std::ios::binary);
    sample.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  ASSERT_GT(sample.size(), 10000u);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
    return dir + "/" + name;
  };
  const std::string first_line = sample.substr(0, sample.find('\n') + 1);
  const std::string rest = sample.substr(first_line.size());
  expect_import_error(write("nul.igs", std::string("8InInterface_P\0\0\0Inter\0\0rotocol\n", 37)),
                      "line 1 is not an IGES record: control byte 0x00 in column 15");
  expect_import_error(write("long.igs", first_line.substr(0, 72) + std::string(20, 'S') + "\n" + rest),
                      "line 1 is not an IGES record: 92 columns");
  expect_import_error(write("letter.igs", first_line + rest.substr(0, 72) + "X" + rest.substr(73)),
                      "line 2 is not an IGES record: no section letter");
  expect_import_error(write("order.igs", rest), "line 1 is not an IGES record: the file does not start");
  expect_import_error(write("truncated.igs", sample.substr(0, sample.find('\n', sample.size() / 2) + 1)),
                      "ends without its Terminate record");
  expect_import_error(write("after.igs", sample + first_line), "a record after the Terminate section");
  // The sample itself, with blank lines after its end and CR LF line ends, reads.
  std::string crlf;
  for (const char c : sample) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto faces = [](const Model& m) {
    std::size_t n = 0;
    for (const Solid& s : m.solids) n += s.patches().size();
    for (const Solid& s : m.open_shells) n += s.patches().size();
    return n;
  };
  const std::size_t sample_faces = faces(io::import_model(test::kSampleData + "iges/bearing.iges"));
  EXPECT_GT(sample_faces, 0u);
  EXPECT_EQ(faces(io::import_model(write("crlf.igs", crlf + "\r\n\n"))), sample_faces);
}

// Found by fuzz/step_import_fuzz: a mangled STEP file whose syntax is sound (entities of unknown
// types, parameters of the wrong kinds) sends OCCT's translator into unbounded recursion through
// an oriented edge, a stack overflow. The reader runs in a child process: its death is an error
// naming the file, and this process goes on.
TEST(ImportErrors, AFileThatCrashesOcctsReaderIsAnErrorNotACrash) {
  const std::string path = std::string(BREP_ORACLE_DATA) + "/oriented_edge_recursion.step";
  expect_import_error(path, "OCCT's reader crashed on the file");
  // And the process can still read a good file.
  EXPECT_FALSE(io::import_model(test::kSampleData + "step/screw.step").solids.empty());
}

// The reader's child is stopped at its time limit (a malformed file can send OCCT into a loop);
// linkrods.step takes OCCT about 0.4 s, so 1 ms is not enough.
TEST(ImportErrors, AReadThatOutlastsItsTimeLimitIsStopped) {
  const std::string path = test::kSampleData + "step/linkrods.step";
  const auto message = [&](double limit) -> std::string {
    io::ImportOptions options;
    options.time_limit = limit;
    try {
      io::import_model(path, options);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const std::string stopped = message(0.001);
  EXPECT_NE(stopped.find(path + ": OCCT's reader was stopped after 0.001 s"), std::string::npos) << stopped;
  EXPECT_NE(message(-1.0).find("time limit (-1) must be finite and not negative"), std::string::npos);
  EXPECT_EQ(message(600.0), "");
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
