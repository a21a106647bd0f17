// Export to STEP (AP214, AP242), IGES and BREP: OCCT finds every exported solid valid with no
// free edges, without sewing; import -> export -> import keeps face counts and volumes (1e-9 by
// the engine's own mass properties, 1e-6 by OCCT's); failures leave no file behind.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <BRepCheck_Analyzer.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "geom/circle.hpp"
#include "brep/primitives.hpp"
#include "brep/text_format.hpp"
#include "brep/validity.hpp"
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#include "io_step/loop_separation.hpp"
#include "io_step/occt_shape.hpp"
#include "io_step/oracle.hpp"
#include "io_step/pinched_loops.hpp"
#include "io_step/same_parameter_edges.hpp"
#include "geom/extrusion.hpp"
#include "tests/oracle/samples.hpp"

namespace brep {
namespace {

using geom::Vec3;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

void expect_valid_without_free_edges(const io::OracleCheck& c, const std::string& what) {
  EXPECT_TRUE(c.valid) << what;
  for (const std::string& p : c.problems) ADD_FAILURE() << what << ": " << p;
  EXPECT_EQ(c.free_edges, 0) << what;
}

struct NamedSolid {
  std::string name;
  Solid solid;
  double volume;  // closed form
};

std::vector<NamedSolid> primitives() {
  const double pi = std::acos(-1.0);
  const Placement tilted{Vec3(0.3, -1.2, 2.0), Vec3(1, 2, 3), Vec3(0, 1, 0)};
  return {
      {"box", make_box(Vec3(1, 2, 3), tilted), 6.0},
      {"sphere", make_sphere(1.5, tilted), 4.0 / 3.0 * pi * 1.5 * 1.5 * 1.5},
      {"cylinder", make_cylinder(0.7, 2.0, tilted), pi * 0.7 * 0.7 * 2.0},
      {"cone", make_cone(1.0, 0.0, 2.0, tilted), pi * 2.0 / 3.0},
      {"truncated_cone", make_cone(1.0, 0.4, 2.0), pi * 2.0 / 3.0 * (1.0 + 0.4 + 0.16)},
      {"torus", make_torus(2.0, 0.5, tilted), 2.0 * pi * pi * 2.0 * 0.25},
      {"blob", make_blob(1.0, 0.2, 7, tilted), 0.0},
  };
}

TEST(Export, PrimitivesAreValidForOcctWithoutFreeEdges) {
  for (const NamedSolid& p : primitives()) {
    Model m;
    m.solids.push_back(p.solid);
    const io::OracleCheck c = io::oracle_check(m);
    expect_valid_without_free_edges(c, p.name);
    EXPECT_EQ(c.faces, static_cast<int>(p.solid.patches().size())) << p.name;
    ASSERT_EQ(c.solids.size(), 1u) << p.name;
    const double volume = p.volume > 0.0 ? p.volume : mass_properties(p.solid).volume;
    EXPECT_NEAR(c.solids[0].volume / volume, 1.0, 1e-7) << p.name;
  }
}

TEST(Export, PrimitivesRoundTripThroughEveryFormat) {
  for (const NamedSolid& p : primitives()) {
    Model m;
    m.solids.push_back(p.solid);
    const double volume = mass_properties(p.solid).volume;
    for (const char* ext : {".step", ".igs", ".brep"}) {
      const std::string path = temp_path(p.name + ext);
      io::export_model(path, m);
      const std::string what = p.name + ext;
      const io::OracleCheck c = io::oracle_check_file(path);
      expect_valid_without_free_edges(c, what);
      const Model back = io::import_model(path);
      ASSERT_EQ(back.solids.size(), 1u) << what;
      EXPECT_EQ(back.solids[0].patches().size(), p.solid.patches().size()) << what;
      EXPECT_TRUE(check(back.solids[0], Tolerance{back.tolerance}).empty()) << what;
      EXPECT_NEAR(mass_properties(back.solids[0]).volume / volume, 1.0, 1e-9) << what;
    }
  }
}

TEST(Export, Ap242IsWrittenAndReadBack) {
  Model m;
  m.solids.push_back(make_torus(3.0, 1.0));
  const std::string path = temp_path("torus242.step");
  io::export_model(path, m, {io::StepSchema::kAp242});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("AP242"), std::string::npos);
  const Model back = io::import_model(path);
  ASSERT_EQ(back.solids.size(), 1u);
  EXPECT_NEAR(mass_properties(back.solids[0]).volume / mass_properties(m.solids[0]).volume, 1.0, 1e-9);
}

TEST(Export, TheLengthUnitIsKeptNotScaled) {
  Model m;
  m.solids.push_back(make_box(Vec3(2, 3, 4)));
  m.length_unit = "inch";
  const std::string step = temp_path("inch.step"), iges = temp_path("inch.igs");
  std::remove(iges.c_str());
  io::export_model(step, m);
  std::ifstream in(step);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("INCH"), std::string::npos);
  const Model back = io::import_model(step);
  EXPECT_EQ(back.length_unit, "inch");
  ASSERT_EQ(back.solids.size(), 1u);
  EXPECT_NEAR(mass_properties(back.solids[0]).volume, 24.0, 24.0 * 1e-9);
  // IGES keeps millimetres only, for now (OCCT's IGES writer scales by a cached unit).
  try {
    io::export_model(iges, m);
    ADD_FAILURE() << "no error for IGES in inches";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("millimetres only"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::ifstream(iges).good());
  m.length_unit = "cubit";
  try {
    io::export_model(temp_path("cubit.step"), m);
    ADD_FAILURE() << "no error for an unknown unit";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cubit"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::import_model(test::kSampleData + "step/screw.step").length_unit, "mm");
}

TEST(Export, SeveralSolidsAndAnOpenShell) {
  Model m;
  m.solids.push_back(make_box(Vec3(1, 1, 1)));
  m.solids.push_back(make_sphere(0.5, {Vec3(3, 0, 0)}));
  Solid sphere = make_sphere(1.0, {Vec3(0, 4, 0)});
  m.open_shells.push_back(Solid({sphere.patches()}, sphere.edges()));
  const std::string path = temp_path("several.step");
  io::export_model(path, m);
  const Model back = io::import_model(path);
  EXPECT_EQ(back.solids.size(), 2u);
  const io::OracleCheck c = io::oracle_check_file(path);
  EXPECT_TRUE(c.valid);
  EXPECT_EQ(c.faces, 6 + 1 + 1);
}

void expect_export_error(const std::string& path, const Model& m, const std::string& fragment) {
  try {
    io::export_model(path, m);
    FAIL() << "no error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// A box with a spherical void, one solid of two shells: valid where the void lies inside the
// box, invalid (BRepCheck_SubshapeNotInShape, not overruled: the rays confirm it) where the
// "void" lies outside it. The oracle only sets aside BRepCheck's one-point nesting verdict
// when rays in every direction contradict it (stress seed 26 case 43).
TEST(Export, AVoidInsideItsSolidIsValidAndOneOutsideIsNot) {
  const Solid box = make_box(Vec3(4, 4, 4));
  for (const auto& [centre, inside] : {std::pair{Vec3(2.1, 1.9, 2.2), true}, std::pair{Vec3(6.5, 2.0, 2.0), false}}) {
    std::vector<TrimmedPatch> patches = box.patches();
    const Solid sphere = make_sphere(1.0, Placement{centre});
    for (TrimmedPatch p : sphere.patches()) {
      p.reversed = !p.reversed;
      patches.push_back(std::move(p));
    }
    Model m;
    m.solids.push_back(link_by_geometry(std::move(patches), 1e-7));
    const io::OracleCheck c = io::oracle_check(m);
    EXPECT_EQ(c.valid, inside) << (inside ? "inside" : "outside");
    EXPECT_TRUE(c.overruled.empty());
    if (!inside) {
      ASSERT_FALSE(c.problems.empty());
      EXPECT_NE(c.problems.front().find("SubshapeNotInShape"), std::string::npos) << c.problems.front();
    }
  }
}

// Stress seed 38 case 98, step 7's difference left this piece (tests/oracle/data/tiny_shell.btx):
// four faces of spheres and boxes of radius about 1, trimmed to a shell 2e-4 across. Its area
// integrals once ran from the domain's edge and their cancellation lost the volume's digits
// (-1.3e-11, the wrong sign: the piece was taken for a void). OCCT's integration on the same
// faces is the reference.
TEST(MassProperties, ATinyShellOfLargeSurfacesHasItsVolume) {
  const std::string path = std::string(BREP_ORACLE_DATA) + "/tiny_shell.btx";
  const Model m = load_text(path, 1e-7);
  ASSERT_EQ(m.solids.size(), 1u);
  const MassProperties ours = mass_properties(m.solids[0]);
  const std::string step = ::testing::TempDir() + "/tiny_shell.step";
  io::export_model(step, m);
  const std::vector<io::OracleSolid> occt = io::oracle_solids(step);
  ASSERT_EQ(occt.size(), 1u);
  ASSERT_GT(occt[0].volume, 0.0);
  EXPECT_NEAR(ours.volume / occt[0].volume, 1.0, 1e-2);
  EXPECT_NEAR(ours.area / occt[0].area, 1.0, 1e-6);
  // No solid of that area encloses more than a ball's volume.
  EXPECT_LT(ours.volume, std::pow(ours.area, 1.5) / (6 * std::sqrt(std::acos(-1.0))));
}

// Stress seed 26 case 43, step 6's union (tests/oracle/data/void_occt_misjudges.btx): a part
// with a void. BRepCheck_Solid classifies one point of the void (its first edge's) against the
// outer shell, and OCCT's classifier takes it for outside at some of the void's faces though
// every ray from it crosses the outer shell once. The export starts the void at a face whose
// point OCCT classifies right, so that OCCT's own check passes; started at a misjudged face (as
// another writer might), the oracle sets the verdict aside because rays confirm the nesting.
TEST(Export, AVoidIsStartedWhereOcctsCheckClassifiesItRight) {
  const Model m = load_text(std::string(BREP_ORACLE_DATA) + "/void_occt_misjudges.btx", 1e-7);
  ASSERT_EQ(m.solids.size(), 1u);
  const TopoDS_Shape shape = io::model_to_shape(m);
  EXPECT_TRUE(BRepCheck_Analyzer(shape).IsValid());
  const io::OracleCheck exported = io::oracle_check(m);
  EXPECT_TRUE(exported.valid);
  EXPECT_TRUE(exported.overruled.empty());
  // And so read back from the STEP file, as another OCCT user would.
  const std::string step = ::testing::TempDir() + "/void.step";
  io::export_model(step, m);
  const io::OracleCheck read_back = io::oracle_check_file(step);
  EXPECT_TRUE(read_back.valid);
  EXPECT_TRUE(read_back.overruled.empty());
  // The void's other starts, each as its own solid.
  TopExp_Explorer solid(shape, TopAbs_SOLID);
  ASSERT_TRUE(solid.More());
  std::vector<TopoDS_Shell> shells;
  for (TopoDS_Iterator it(solid.Current()); it.More(); it.Next()) shells.push_back(TopoDS::Shell(it.Value()));
  ASSERT_EQ(shells.size(), 2u);
  std::vector<TopoDS_Shape> faces;
  for (TopoDS_Iterator it(shells[1]); it.More(); it.Next()) faces.push_back(it.Value());
  int misjudged = 0;
  for (std::size_t first = 0; first < faces.size(); ++first) {
    BRep_Builder builder;
    TopoDS_Shell started;
    builder.MakeShell(started);
    for (std::size_t k = 0; k < faces.size(); ++k) builder.Add(started, faces[(first + k) % faces.size()]);
    started.Closed(true);
    TopoDS_Solid two;
    builder.MakeSolid(two);
    builder.Add(two, shells[0]);
    builder.Add(two, started);
    if (BRepCheck_Analyzer(two).IsValid()) continue;
    ++misjudged;
    const std::string path = ::testing::TempDir() + "/void_misjudged.brep";
    ASSERT_TRUE(BRepTools::Write(two, path.c_str()));
    const io::OracleCheck c = io::oracle_check_file(path);
    EXPECT_TRUE(c.valid) << "started at face " << first;
    ASSERT_FALSE(c.overruled.empty()) << "started at face " << first;
    EXPECT_NE(c.overruled.front().find("SubshapeNotInShape"), std::string::npos) << c.overruled.front();
  }
  EXPECT_GE(misjudged, 1);  // OCCT 7.6 misjudges the point of the void's first face as written before
}

TEST(ExportErrors, NothingIsLostOrHalfWritten) {
  Model box;
  box.solids.push_back(make_box(Vec3(1, 1, 1)));
  expect_export_error(temp_path("model.obj"), box, "not a STEP, IGES or BREP extension");
  expect_export_error(temp_path("no/such/dir/box.step"), box, "box.step");
  // An existing file is kept as it was when the export fails.
  const std::string existing = temp_path("existing.step");
  std::ofstream(existing) << "keep me\n";
  expect_export_error(existing, Model{}, "empty");
  std::ifstream in(existing);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep me");
  for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir())) {
    EXPECT_EQ(entry.path().filename().string().rfind(".partial-", 0), std::string::npos) << entry.path();
  }
}

// Round trips known to fail, with the reason; each is its own work.
const std::map<std::string, std::string> kRoundTripKnownBad = {
    {"occ/Ball.brep via .step",
     "OCCT's STEP reader moves part of a loop of solid 1 face 0 (a sphere with a pocket across its seam) by one "
     "period, beyond the seam; the importer moves only whole loops into the domain"},
};

// Models at most this loose (in their own units) round-trip within 1e-9 of their volume.
constexpr double kCleanTolerance = 1e-6;

class SampleRoundTrip : public ::testing::TestWithParam<std::string> {};

// Import -> export -> import on OCCT's samples, through STEP and IGES.
TEST_P(SampleRoundTrip, ValidSameFacesSameVolumes) {
  const std::string name = GetParam();
  test::SampleModel sample = test::load_sample(name);
  if (!sample.model) GTEST_SKIP() << sample.skip_reason;
  Model& model = *sample.model;
  const std::vector<io::OracleSolid> original = io::oracle_solids(test::kSampleData + name);
  std::vector<MassProperties> before;
  for (const Solid& s : model.solids) before.push_back(mass_properties(s));
  // Files whose gaps exceed the precision OCCT's readers assume are healed on reading: their
  // trims may move within the file's tolerance, anywhere on the surface.
  for (const char* ext : {".step", ".igs"}) {
    const std::string what = name + " via " + ext;
    if (kRoundTripKnownBad.count(what)) {
      std::cout << "skipped, known: " << what << ": " << kRoundTripKnownBad.at(what) << "\n";
      continue;
    }
    const std::string path = temp_path(test::test_name(name) + ext);
    io::export_model(path, model);
    const io::OracleCheck c = io::oracle_check_file(path);
    // Open shells have free edges by nature; closed solids must have none.
    if (model.open_shells.empty()) expect_valid_without_free_edges(c, what);
    ASSERT_EQ(c.solids.size(), original.size()) << what;
    for (std::size_t i = 0; i < original.size(); ++i) {
      EXPECT_EQ(c.solids[i].faces, original[i].faces) << what << " solid " << i;
      const double healing = model.tolerance > kCleanTolerance ? model.tolerance * original[i].area : 0.0;
      EXPECT_NEAR(c.solids[i].volume, original[i].volume, 1e-6 * std::abs(original[i].volume) + healing)
          << what << " solid " << i;
    }
    const Model back = io::import_model(path);
    ASSERT_EQ(back.solids.size(), model.solids.size()) << what;
    for (std::size_t i = 0; i < model.solids.size(); ++i) {
      EXPECT_EQ(back.solids[i].patches().size(), model.solids[i].patches().size()) << what << " solid " << i;
      const MassProperties after = mass_properties(back.solids[i]);
      const double healing = model.tolerance > kCleanTolerance ? model.tolerance * before[i].area : 0.0;
      EXPECT_NEAR(after.volume, before[i].volume, 1e-9 * std::abs(before[i].volume) + healing)
          << what << " solid " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(OcctSamples, SampleRoundTrip, ::testing::ValuesIn(test::sample_files()),
                         [](const auto& param_info) { return test::test_name(param_info.param); });

// occ/Axis_of_bearing.brep: imported planes and cylinders meet in circles whose 3D curve (OCCT's
// rational parametrisation) and cylinder pcurve (the engine's) trace the circle at different
// parameters. The export makes them agree exactly (the 3D curve the image of the iso-line, the
// plane's pcurve its preimage) instead of leaving OCCT to re-approximate the pcurves (degree
// 11, 480 to 690 poles): no pcurve goes out of higher degree than the model's trims or with
// more poles than its largest trim or surface net (a plane's preimage of a cylinder's iso-line
// has that line's poles), and every edge keeps the model's tolerance.
TEST(Export, ImportedEdgesGoOutSameParameterWithoutReapproximation) {
  test::SampleModel sample = test::load_sample("occ/Axis_of_bearing.brep");
  ASSERT_TRUE(sample.model) << sample.skip_reason;
  const Model& model = *sample.model;
  int poles = 0, degree = 0;
  for (const Solid& s : model.solids) {
    for (const TrimmedPatch& p : s.patches()) {
      poles = std::max({poles, p.surface.count_u(), p.surface.count_v()});
      for (int l = 0; l < p.region.size(); ++l) {
        for (const TrimSegment& seg : p.region.loop(l).segments()) {
          poles = std::max(poles, static_cast<int>(seg.curve.homogeneous_points().size()));
          degree = std::max(degree, seg.curve.degree());
        }
      }
    }
  }
  const TopoDS_Shape shape = io::model_to_shape(model);
  int edges = 0, larger = 0, looser = 0;
  for (TopExp_Explorer x(shape, TopAbs_EDGE); x.More(); x.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(x.Current());
    ++edges;
    if (BRep_Tool::Tolerance(edge) > model.tolerance) ++looser;
    TopLoc_Location location;
    for (int k = 1;; ++k) {
      Handle(Geom2d_Curve) pcurve;
      Handle(Geom_Surface) surface;
      Standard_Real f, l;
      BRep_Tool::CurveOnSurface(edge, pcurve, surface, location, f, l, k);
      if (pcurve.IsNull()) break;
      const Handle(Geom2d_BSplineCurve) bs = Handle(Geom2d_BSplineCurve)::DownCast(pcurve);
      ASSERT_FALSE(bs.IsNull());
      if (bs->NbPoles() > poles || bs->Degree() > degree) ++larger;
    }
  }
  EXPECT_GT(edges, 100);
  EXPECT_EQ(larger, 0) << "pcurves re-approximated, of " << edges << " edges";
  EXPECT_EQ(looser, 0) << "edges looser than the model's tolerance " << model.tolerance;
  expect_valid_without_free_edges(io::oracle_check(model), "occ/Axis_of_bearing.brep exported");
}

// A cylinder's iso-line traces the circle in the cylinder's own rational parametrisation
// (knots at quarter turns); an arc of that circle built on its own (three pieces from 0.5 to
// 5.0 radians) runs at other parameters between the same ends. The line remade to follow the arc traces it at every
// parameter, to rounding.
TEST(SameParameterEdges, AStraightPcurveFollowsAConicInAnotherParametrisation) {
  const Vec3 x(0.6, 0.8, 0.0), y(-0.8, 0.6, 0.0), centre(1.0, -2.0, 0.5), height(0.0, 0.0, 3.0);
  const double r = 1.7, v = 0.4, a = 0.5, b = 5.0;
  const geom::NurbsSurface cylinder = geom::extrusion(geom::circle<3>(centre, x, y, r), height);
  const double pi = std::acos(-1.0);
  const double ua = geom::unit_arc_parameter(0.0, 2.0 * pi, a), ub = geom::unit_arc_parameter(0.0, 2.0 * pi, b);
  const geom::NurbsCurve2 line(1, {a, a, b, b}, {geom::Vec2(ua, v), geom::Vec2(ub, v)});
  const geom::NurbsCurve3 arc = geom::circle_arc<3>(centre + v * height, x, y, r, a, b);
  ASSERT_GT(io::parameter_deviation(cylinder, line, arc), 1e-3);  // the parametrisations differ
  const std::optional<geom::NurbsCurve2> followed = io::line_following(cylinder, line, arc);
  ASSERT_TRUE(followed.has_value());
  EXPECT_EQ(followed->degree(), 1);
  EXPECT_LE(io::parameter_deviation(cylinder, *followed, arc), 1e-13);
  for (int i = 0; i <= 500; ++i) {
    const double t = a + (b - a) * i / 500;
    const geom::Vec2 uv = followed->evaluate(t);
    EXPECT_NEAR(uv.y(), v, 1e-15);
    EXPECT_LE((cylinder.evaluate(uv.x(), uv.y()) - arc.evaluate(t)).norm(), 1e-13) << t;
  }
}

// Loops of one face that run close are exported on finer spans, the same curves; loops far
// apart keep theirs.
TEST(LoopSeparation, TrimsNearAnotherLoopAreRefinedTheSameCurves) {
  const geom::NurbsCurve2 outer = geom::circle<2>(geom::Vec2(0.5, 0.5), geom::Vec2(1, 0), geom::Vec2(0, 1), 0.3 + 1e-6);
  const geom::NurbsCurve2 inner = geom::circle<2>(geom::Vec2(0.5, 0.5), geom::Vec2(1, 0), geom::Vec2(0, 1), 0.3);
  const geom::NurbsCurve2 far = geom::circle<2>(geom::Vec2(0.5, 0.5), geom::Vec2(1, 0), geom::Vec2(0, 1), 0.1);
  const auto out = io::separated_loops({{&outer}, {&inner}, {&far}}, 1e-9);
  ASSERT_EQ(out.size(), 3u);
  const auto spans = [](const geom::NurbsCurve2& c) {
    std::vector<double> k = c.knots();
    k.erase(std::unique(k.begin(), k.end()), k.end());
    return static_cast<int>(k.size()) - 1;
  };
  EXPECT_EQ(spans(out[2][0]), spans(far));
  for (int i = 0; i < 2; ++i) {
    const geom::NurbsCurve2& before = i == 0 ? outer : inner;
    const geom::NurbsCurve2& after = out[static_cast<std::size_t>(i)][0];
    EXPECT_GT(spans(after), 64 * spans(before));
    for (int k = 0; k <= 100; ++k) {
      const double t = before.first_param() + (before.last_param() - before.first_param()) * k / 100.0;
      EXPECT_LT((after.evaluate(t) - before.evaluate(t)).norm(), 1e-15);
    }
    // Every span's chord within ten gaps of its arc.
    std::vector<double> k = after.knots();
    k.erase(std::unique(k.begin(), k.end()), k.end());
    for (std::size_t j = 0; j + 1 < k.size(); ++j) {
      const geom::Vec2 mid = after.evaluate(0.5 * (k[j] + k[j + 1]));
      const geom::Vec2 chord = 0.5 * (after.evaluate(k[j]) + after.evaluate(k[j + 1]));
      EXPECT_LE((mid - chord).norm(), io::kChordSagPerGap * 1e-6 * 1.01);
    }
  }
}

// A loop through a vertex twice at one point of the domain (a hole touching the boundary at a
// corner) becomes two loops; one passing a vertex at two points (a cylinder's seam vertex,
// at both ends of the seam in the domain) stays one.
TEST(PinchedLoops, SplitAtAVertexPassedTwiceAtOnePoint) {
  using geom::Vec2;
  // The L of an outer boundary (vertices 0-5) with a hole (vertices 6-8) hung at vertex 3.
  const std::vector<io::SegmentStart> pinched{{0, Vec2(0, 0)},      {1, Vec2(1, 0)},      {2, Vec2(1, 1)},
                                              {3, Vec2(0.25, 1)},   {4, Vec2(0.25, 0.5)}, {6, Vec2(0.75, 0.5)},
                                              {7, Vec2(0.75, 0.25)}, {8, Vec2(0.25, 0.25)}, {4, Vec2(0.25, 0.5)},
                                              {5, Vec2(0, 0.5)}};
  const std::vector<std::vector<int>> parts = io::split_pinched_loop(pinched, 1e-9);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0], (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(parts[1], (std::vector<int>{0, 1, 2, 3, 8, 9}));
  // A cylinder's side: bottom circle from the seam vertex 0, the seam up, the top circle
  // backwards from vertex 1, the seam down; vertex 0 starts two segments, at u = 0 and 2 pi.
  const double pi2 = 2 * std::acos(-1.0);
  const std::vector<io::SegmentStart> seam{{0, Vec2(0, 0)}, {0, Vec2(pi2, 0)}, {1, Vec2(pi2, 1)}, {1, Vec2(0, 1)}};
  const std::vector<std::vector<int>> whole = io::split_pinched_loop(seam, 1e-9);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0], (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace brep
