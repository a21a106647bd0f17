// The brep executable as a user runs it: exit codes and the first lines it prints.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

CliRun run_cli(const std::string& args) {
  const std::string command = std::string(BREP_CLI_PATH) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(Cli, VersionAndHelp) {
  const CliRun v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("brep ", 0), 0u) << v.output;
  const CliRun h = run_cli("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("usage: brep"), std::string::npos) << h.output;
  EXPECT_EQ(run_cli("help").exit_code, 0);
}

TEST(Cli, UnknownCommandsAndOptionsAreOneLineUsageErrors) {
  const CliRun c = run_cli("frobnicate");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.output.find("unknown command 'frobnicate'"), std::string::npos) << c.output;
  EXPECT_EQ(std::count(c.output.begin(), c.output.end(), '\n'), 1) << c.output;
  const CliRun o = run_cli("--frobnicate");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.output.find("unknown option '--frobnicate'"), std::string::npos) << o.output;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
  EXPECT_EQ(run_cli("").exit_code, 2);
}

std::string temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// The number after "volume: " in `brep info` output, NaN when there is none.
double printed_volume(const std::string& output) {
  const auto at = output.find("volume: ");
  return at == std::string::npos ? std::nan("") : std::strtod(output.c_str() + at + 8, nullptr);
}

// The number of field `key` in a --json object, NaN when there is none; `last`: its last
// occurrence (a total after per-item fields of the same name).
double json_number(const std::string& output, const std::string& key, bool last = false) {
  const std::string field = "\"" + key + "\":";
  const std::size_t at = last ? output.rfind(field) : output.find(field);
  return at == std::string::npos ? std::nan("") : std::strtod(output.c_str() + at + field.size(), nullptr);
}

TEST(Cli, MakeWritesAValidPrimitiveThatInfoReads) {
  const std::string file = temp("sphere.btx");
  const CliRun made = run_cli("make sphere --radius 2 --center 1,2,3 -o " + file);
  EXPECT_EQ(made.exit_code, 0) << made.output;
  const CliRun info = run_cli("info " + file + " --json");
  EXPECT_EQ(info.exit_code, 0) << info.output;
  // The JSON carries the fields of DESIGN.md with the sphere's closed-form volume.
  for (const char* field : {"\"solids\":1", "\"patches\":1", "\"loops\":1", "\"valid\":true", "\"bbox\":[",
                            "\"defects\":[]", "\"volume\":33.51032163829"}) {
    EXPECT_NE(info.output.find(field), std::string::npos) << field << " in " << info.output;
  }
  EXPECT_EQ(run_cli("check " + file).exit_code, 0);
}

TEST(Cli, EveryPrimitiveKindIsValid) {
  for (const char* kind : {"box --size 1,2,3", "cylinder --height 3", "cone --top-radius 0.5", "torus", "blob --seed 4"}) {
    const std::string file = temp("kind.btx");
    const CliRun made = run_cli(std::string("make ") + kind + " -o " + file);
    EXPECT_EQ(made.exit_code, 0) << kind << ": " << made.output;
    EXPECT_NE(made.output.find("valid: yes"), std::string::npos) << made.output;
    EXPECT_EQ(run_cli("check " + file).exit_code, 0) << kind;
  }
}

TEST(Cli, BadInputGetsOneClearLineAndANonZeroExit) {
  const CliRun missing = run_cli("info /nonexistent/x.btx");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("error: /nonexistent/x.btx: cannot open"), std::string::npos) << missing.output;
  const CliRun option = run_cli("make sphere --radius two -o " + temp("x.btx"));
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.output.find("'two' is not a finite number"), std::string::npos) << option.output;
  const CliRun value = run_cli("make sphere --radius -1 -o " + temp("neg.btx"));
  EXPECT_EQ(value.exit_code, 1);
  EXPECT_NE(value.output.find("sphere radius must be positive"), std::string::npos) << value.output;
  EXPECT_FALSE(std::ifstream(temp("neg.btx")).good()) << "nothing written on failure";
  const CliRun kind = run_cli("make wedge -o " + temp("w.btx"));
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_NE(kind.output.find("unknown primitive 'wedge'"), std::string::npos) << kind.output;
  const CliRun format = run_cli("make box -o " + temp("b.xyz"));
  EXPECT_EQ(format.exit_code, 1);
  EXPECT_NE(format.output.find("format is not supported"), std::string::npos) << format.output;
  {
    std::ofstream garbage(temp("garbage.btx"));
    garbage << "btx 1\nmodel 1 0\nsolid 1 0\npatch 0\nsurface 3 3 2 2\n";
  }
  const CliRun broken = run_cli("info " + temp("garbage.btx"));
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.output.find("garbage.btx:5:"), std::string::npos) << broken.output;
  EXPECT_EQ(std::count(broken.output.begin(), broken.output.end(), '\n'), 1) << broken.output;
}

#if BREP_WITH_OCCT
TEST(Cli, MakeWritesStepAndConvertGoesBetweenEveryFormat) {
  const std::string step = temp("torus.step");
  const CliRun made = run_cli("make torus --major 3 --minor 1 -o " + step + " --schema ap242");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  std::ifstream in(step);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("AP242"), std::string::npos);
  const double pi = 3.14159265358979323846;
  const double volume = 2.0 * pi * pi * 3.0 * 1.0;
  for (const char* out : {"torus.igs", "torus.brep", "torus.btx", "torus2.stp"}) {
    const CliRun converted = run_cli("convert " + step + " " + temp(out));
    ASSERT_EQ(converted.exit_code, 0) << out << ": " << converted.output;
    const CliRun info = run_cli("info " + temp(out));
    EXPECT_NEAR(printed_volume(info.output), volume, 1e-9 * volume) << out << ": " << info.output;
    EXPECT_NE(info.output.find("valid: yes"), std::string::npos) << out << ": " << info.output;
  }
}

TEST(Cli, ConvertErrorsNameTheFileAndWriteNothing) {
  std::remove(temp("out.igs").c_str());
  const CliRun missing = run_cli("convert " + temp("nothing.step") + " " + temp("out.igs"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("nothing.step: no such file"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::ifstream(temp("out.igs")).good());
  ASSERT_EQ(run_cli("make box -o " + temp("box.btx")).exit_code, 0);
  const CliRun format = run_cli("convert " + temp("box.btx") + " " + temp("box.xyz"));
  EXPECT_EQ(format.exit_code, 1);
  EXPECT_NE(format.output.find("box.xyz"), std::string::npos) << format.output;
  std::remove(temp("unwritten.step").c_str());
  const CliRun schema = run_cli("convert " + temp("box.btx") + " " + temp("unwritten.step") + " --schema ap999");
  EXPECT_EQ(schema.exit_code, 2);
  EXPECT_NE(schema.output.find("ap214 or ap242"), std::string::npos) << schema.output;
  EXPECT_FALSE(std::ifstream(temp("unwritten.step")).good());
  EXPECT_EQ(run_cli("convert " + temp("box.btx")).exit_code, 2);
}
#endif

TEST(Cli, ClassifyPrintsOneWordPerPointInOrder) {
  const std::string box = temp("unit.btx");
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + box).exit_code, 0);
  {
    std::ofstream points(temp("points.txt"));
    points << "# inside, on a face, on an edge, outside\n1 1 1\n\n2 1 1\n2 2 1\n3 1 1\n";
  }
  const CliRun words = run_cli("classify " + box + " " + temp("points.txt"));
  EXPECT_EQ(words.exit_code, 0) << words.output;
  EXPECT_EQ(words.output, "in\non\non\nout\n");
  const CliRun json = run_cli("classify " + box + " - --json < " + temp("points.txt"));
  EXPECT_EQ(json.exit_code, 0) << json.output;
  EXPECT_NE(json.output.find("\"in\":1"), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("\"on\":2"), std::string::npos) << json.output;
  {
    std::ofstream bad(temp("bad.txt"));
    bad << "1 1 1\n1 two 3\n";
  }
  const CliRun malformed = run_cli("classify " + box + " " + temp("bad.txt"));
  EXPECT_EQ(malformed.exit_code, 1);
  EXPECT_NE(malformed.output.find("bad.txt:2:"), std::string::npos) << malformed.output;
}

TEST(Cli, CheckFailsOnAnOpenShell) {
  // A box written by make, with its last patch block cut out of the file: four edges lose
  // their twins.
  const std::string file = temp("open_box.btx");
  ASSERT_EQ(run_cli("make box -o " + file).exit_code, 0);
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto last_patch = text.rfind("patch ");
  text = text.substr(0, last_patch);
  text.replace(text.find("solid 6"), 7, "solid 5");
  std::ofstream(temp("open.btx")) << text;
  const CliRun check = run_cli("check " + temp("open.btx") + " --json");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("\"valid\":false"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("unmatched edge"), std::string::npos) << check.output;
}

// A box and, linked into the same solid, a ball turned inside out beside it: one outer shell
// and one void, as brep::check counts them, but the void lies outside (tests/apps/data).
TEST(Cli, CheckFailsOnAVoidOutsideItsSolid) {
  const CliRun check = run_cli("check " + std::string(BREP_TEST_DATA) + "/void_outside.btx");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("misnested shells: solid 0: the void of patch 6 lies outside the outer shell"),
            std::string::npos)
      << check.output;
  // The same box with the ball taken out inside it is valid.
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + temp("void_box.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make sphere --radius 0.5 --center 1,1,1 -o " + temp("void_ball.btx")).exit_code, 0);
  const CliRun cut = run_cli("boolean difference " + temp("void_box.btx") + " " + temp("void_ball.btx") + " -o " +
                             temp("holed_box.btx"));
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  const CliRun holed = run_cli("check " + temp("holed_box.btx"));
  EXPECT_EQ(holed.exit_code, 0) << holed.output;
  EXPECT_NE(holed.output.find("patches: 7"), std::string::npos) << holed.output;
}

TEST(Cli, IntersectWritesTheCurvesOfEveryFacePair) {
  // A sphere of radius 1.2 about (0.3, 0.2, 0.1) against the box [-1, 1]^3: it crosses the
  // faces x = 1, z = 1 and z = -1, and touches y = -1 at one point.
  ASSERT_EQ(run_cli("make box --size 2,2,2 --center -1,-1,-1 -o " + temp("ssi_box.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make sphere --radius 1.2 --center 0.3,0.2,0.1 -o " + temp("ssi_sphere.btx")).exit_code, 0);
  const std::string pair = temp("ssi_box.btx") + " " + temp("ssi_sphere.btx");
  const CliRun json = run_cli("intersect " + pair + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_NE(json.output.find("\"tangent_point\""), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("\"nodes\":1"), std::string::npos) << json.output;
  const auto at = json.output.find("\"max_deviation\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::stod(json.output.substr(at + 16)), 1e-8);
  if (BREP_WITH_OCCT) {
    const CliRun written = run_cli("intersect " + pair + " -o " + temp("ssi_curves.step"));
    ASSERT_EQ(written.exit_code, 0) << written.output;
    EXPECT_NE(written.output.find("wrote"), std::string::npos) << written.output;
    EXPECT_TRUE(std::ifstream(temp("ssi_curves.step")).good());
  }
  EXPECT_EQ(run_cli("intersect " + pair).exit_code, 2);  // neither -o nor --json
  const CliRun missing = run_cli("intersect " + temp("ssi_none.btx") + " " + temp("ssi_box.btx") + " --json");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("ssi_none.btx"), std::string::npos) << missing.output;
}

TEST(Cli, IntersectTellsCoaxialWallsApartCoincidentOrAmbiguousByTheTolerance) {
  // Coaxial cylinders of radius 1 and 1 + d with the same caps: the caps are coincident, the
  // walls apart (d beyond 4 tolerances), one (within it) or neither (between).
  ASSERT_EQ(run_cli("make cylinder --radius 1 -o " + temp("wall_1.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make cylinder --radius 1.000001 -o " + temp("wall_2.btx")).exit_code, 0);
  const std::string pair = temp("wall_1.btx") + " " + temp("wall_2.btx");
  auto summary = [&](const std::string& options) {
    const CliRun r = run_cli("intersect " + pair + " --json" + options);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return std::array<double, 3>{json_number(r.output, "branches", true), json_number(r.output, "regions", true),
                                 json_number(r.output, "ambiguous_offsets", true)};
  };
  // The walls 1e-6 apart at the models' tolerance 1e-7: no branch between them; each wall
  // still meets the other's two cap planes (4 circles).
  const std::array<double, 3> apart = summary("");
  EXPECT_EQ(apart[0], 4);
  EXPECT_EQ(apart[1], 2) << "the two pairs of caps";
  EXPECT_EQ(apart[2], 0);
  EXPECT_EQ(summary(" --tolerance 1e-5")[1], 3) << "caps and walls, all coincident";
  EXPECT_EQ(summary(" --tolerance 4e-7")[2], 1) << "the walls between 1 and 4 tolerances apart";
  EXPECT_EQ(run_cli("intersect " + pair + " --json --tolerance 0").exit_code, 2);
}

TEST(Cli, BooleanDrillsABoxAndReportsEmptyResults) {
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + temp("bool_box.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make cylinder --radius 0.5 --height 4 --center 1,1,-1 -o " + temp("bool_drill.btx")).exit_code, 0);
  const std::string pair = temp("bool_box.btx") + " " + temp("bool_drill.btx");
  const CliRun cut = run_cli("boolean difference " + pair + " -o " + temp("bool_drilled.btx"));
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  const double pi = 3.14159265358979323846;
  const CliRun info = run_cli("info " + temp("bool_drilled.btx"));
  EXPECT_NEAR(printed_volume(info.output), 8.0 - pi * 0.25 * 2.0, 1e-9 * 8.0) << info.output;
  EXPECT_NE(info.output.find("valid: yes"), std::string::npos) << info.output;
  const CliRun json = run_cli("boolean union " + pair + " -o " + temp("bool_union.btx") + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  EXPECT_NE(json.output.find("\"op\":\"union\""), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("\"valid\":true"), std::string::npos) << json.output;
  // Disjoint operands: an empty intersection is reported, not an error.
  ASSERT_EQ(run_cli("make sphere --center 9,9,9 -o " + temp("bool_far.btx")).exit_code, 0);
  const CliRun empty = run_cli("boolean intersection " + temp("bool_box.btx") + " " + temp("bool_far.btx") + " -o " +
                               temp("bool_empty.btx"));
  EXPECT_EQ(empty.exit_code, 0) << empty.output;
  EXPECT_NE(empty.output.find("empty"), std::string::npos) << empty.output;
  // Written as an empty model, so that no file from an earlier run stands for this result.
  const CliRun none = run_cli("info " + temp("bool_empty.btx"));
  EXPECT_EQ(none.exit_code, 0) << none.output;
  EXPECT_NE(none.output.find("solids: 0"), std::string::npos) << none.output;
  EXPECT_EQ(run_cli("boolean xor " + pair + " -o " + temp("bool_x.btx")).exit_code, 2);
  EXPECT_EQ(run_cli("boolean union " + pair).exit_code, 2);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// --threads: the same file from one thread as from two; a negative count is a usage error.
TEST(Cli, BooleanWritesTheSameBitsOnAnyNumberOfThreads) {
  ASSERT_EQ(run_cli("make torus --major 0.8 --minor 0.3 -o " + temp("thr_torus.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make sphere --radius 0.6 --center 0.7,0.2,0.1 -o " + temp("thr_ball.btx")).exit_code, 0);
  const std::string pair = temp("thr_torus.btx") + " " + temp("thr_ball.btx");
  ASSERT_EQ(run_cli("boolean union " + pair + " -o " + temp("thr_1.btx") + " --threads 1").exit_code, 0);
  ASSERT_EQ(run_cli("boolean union " + pair + " -o " + temp("thr_2.btx") + " --threads 2").exit_code, 0);
  const std::string one = file_bytes(temp("thr_1.btx"));
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, file_bytes(temp("thr_2.btx")));
  const CliRun bad = run_cli("boolean union " + pair + " -o " + temp("thr_bad.btx") + " --threads -1");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--threads"), std::string::npos) << bad.output;
}

// The README's main job (scripts/demo.sh) on the bundled solids: the blob drilled, written as
// STEP, checked, meshed to a closed STL and ray-traced to a PNG.
TEST(Cli, TheMainJobDrillsTheBundledBlobToStepStlAndPng) {
  const std::string data = BREP_EXAMPLES_DATA;
  const std::string step = temp("main_drilled_blob.step");
  const CliRun cut = run_cli("boolean difference " + data + "/blob.btx " + data + "/drill.btx -o " + step);
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  EXPECT_NE(cut.output.find("valid: yes"), std::string::npos) << cut.output;
  const CliRun check = run_cli("check " + step);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const CliRun mesh = run_cli("mesh " + step + " -o " + temp("main_drilled_blob.stl") + " --json");
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  EXPECT_NE(mesh.output.find("\"closed\":true"), std::string::npos) << mesh.output;
  const CliRun render = run_cli("render " + step + " -o " + temp("main_drilled_blob.png") + " --size 64x48 --colors-from " +
                                data + "/blob.btx");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  EXPECT_EQ(file_bytes(temp("main_drilled_blob.png")).substr(1, 3), "PNG");
}

// Boxes a micrometre apart: two solids at the default tolerance, one with --fuzzy 1e-5.
TEST(Cli, BooleanFuzzyMergesNearCoincidentFaces) {
  ASSERT_EQ(run_cli("make box -o " + temp("fuzzy_a.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make box --size 0.5,0.75,1 --center 0.25,0.125,1.000001 -o " + temp("fuzzy_b.btx")).exit_code, 0);
  const std::string pair = temp("fuzzy_a.btx") + " " + temp("fuzzy_b.btx") + " -o " + temp("fuzzy_u.btx");
  const CliRun apart = run_cli("boolean union " + pair);
  ASSERT_EQ(apart.exit_code, 0) << apart.output;
  EXPECT_NE(apart.output.find("solids: 2"), std::string::npos) << apart.output;
  const CliRun merged = run_cli("boolean union " + pair + " --fuzzy 1e-5");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("solids: 1"), std::string::npos) << merged.output;
  EXPECT_NE(merged.output.find("valid: yes"), std::string::npos) << merged.output;
  EXPECT_NEAR(printed_volume(merged.output), 1.375, 0.375 * 1e-5) << merged.output;
  EXPECT_EQ(run_cli("boolean union " + pair + " --fuzzy -1").exit_code, 2);
  EXPECT_EQ(run_cli("boolean union " + pair + " --fuzzy nan").exit_code, 2);
}

// Boxes overlapping by exactly the tolerance (1e-7): no valid union at it, one at twice it,
// which the CLI says; --tolerance-growth 1 makes that an error, and bad values are refused.
TEST(Cli, BooleanGrowsTheToleranceForFacesOneToleranceApart) {
  ASSERT_EQ(run_cli("make box -o " + temp("grow_a.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make box --size 1,0.5,0.75 --center 0.9999999,0.2,0.1 -o " + temp("grow_b.btx")).exit_code, 0);
  const std::string pair = temp("grow_a.btx") + " " + temp("grow_b.btx") + " -o " + temp("grow_u.btx");
  const CliRun grown = run_cli("boolean union " + pair);
  ASSERT_EQ(grown.exit_code, 0) << grown.output;
  EXPECT_NE(grown.output.find("made at 2e-07"), std::string::npos) << grown.output;
  EXPECT_NE(grown.output.find("valid: yes"), std::string::npos) << grown.output;
  // 1 + 0.375 less the overlap 1e-7 x 0.5 x 0.75, within the grown tolerance times the area.
  EXPECT_NEAR(printed_volume(grown.output), 1.375 - 3.75e-8, 2e-7 * 8.5) << grown.output;
  const CliRun json = run_cli("boolean union " + pair + " --json");
  EXPECT_NE(json.output.find("\"tolerance\":1.9999999999999999e-07"), std::string::npos) << json.output;
  const CliRun strict = run_cli("boolean union " + pair + " --tolerance-growth 1");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("the result is not valid"), std::string::npos) << strict.output;
  EXPECT_EQ(run_cli("boolean union " + pair + " --tolerance-growth 0.5").exit_code, 2);
  EXPECT_EQ(run_cli("boolean union " + pair + " --tolerance-growth inf").exit_code, 2);
}

TEST(Cli, MeshWritesAClosedMeshOfABooleanResult) {
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + temp("mesh_box.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make cylinder --radius 0.5 --height 4 --center 1,1,-1 -o " + temp("mesh_drill.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("boolean difference " + temp("mesh_box.btx") + " " + temp("mesh_drill.btx") + " -o " +
                    temp("mesh_drilled.btx")).exit_code, 0);
  const CliRun mesh = run_cli("mesh " + temp("mesh_drilled.btx") + " -o " + temp("mesh_drilled.stl") + " --tol 0.001 --json");
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  EXPECT_NE(mesh.output.find("\"closed\":true"), std::string::npos) << mesh.output;
  EXPECT_NE(mesh.output.find("\"oriented\":true"), std::string::npos) << mesh.output;
  // The binary STL holds 50 bytes per triangle after its 84-byte header.
  std::ifstream stl(temp("mesh_drilled.stl"), std::ios::binary | std::ios::ate);
  ASSERT_TRUE(stl.good());
  const long bytes = static_cast<long>(stl.tellg());
  const std::size_t at = mesh.output.find("\"triangles\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(bytes, 84 + 50 * std::stol(mesh.output.substr(at + 12)));
  // The mesh volume is the drilled box's within the tolerance times the area.
  const std::size_t v = mesh.output.find("\"volume\":");
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(std::stod(mesh.output.substr(v + 9)), 8.0 - pi * 0.25 * 2.0, 0.001 * 30.0) << mesh.output;
  const CliRun text = run_cli("mesh " + temp("mesh_drilled.btx") + " -o " + temp("mesh_drilled.obj") + " --angle 10");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("closed: yes, oriented: yes"), std::string::npos) << text.output;
  // convert writes meshes too; bad arguments are usage errors, and nothing is written.
  EXPECT_EQ(run_cli("convert " + temp("mesh_drilled.btx") + " " + temp("mesh_drilled.glb")).exit_code, 0);
  EXPECT_EQ(run_cli("mesh " + temp("mesh_drilled.btx") + " -o " + temp("mesh_drilled.xyz")).exit_code, 2);
  EXPECT_EQ(run_cli("mesh " + temp("mesh_drilled.btx") + " -o " + temp("mesh_bad.stl") + " --angle 95").exit_code, 2);
  EXPECT_EQ(run_cli("mesh " + temp("mesh_drilled.btx") + " -o " + temp("mesh_bad.stl") + " --tol -1").exit_code, 2);
  EXPECT_FALSE(std::ifstream(temp("mesh_bad.stl")).good());
  const CliRun missing = run_cli("mesh " + temp("no_such_model.btx") + " -o " + temp("mesh_bad.stl"));
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("no_such_model.btx"), std::string::npos) << missing.output;
}

TEST(Cli, RenderWritesAPictureOfTheRequestedSize) {
  ASSERT_EQ(run_cli("make torus --major 2 --minor 0.5 -o " + temp("render_torus.btx")).exit_code, 0);
  const CliRun r = run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_torus.png") +
                           " --size 64x48 --view top --samples 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream png(temp("render_torus.png"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 64);
  EXPECT_EQ(be32(20), 48);
  EXPECT_EQ(run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_z.png") +
                    " --size 64x48 --zebra --projection perspective --view 1,2,-1").exit_code, 0);
  EXPECT_EQ(run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_bad.png") + " --size 64").exit_code, 2);
  EXPECT_EQ(run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_bad.png") + " --view sideways").exit_code, 2);
  EXPECT_EQ(run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_bad.png") + " --samples 3").exit_code, 2);
  EXPECT_EQ(run_cli("render " + temp("render_torus.btx") + " -o " + temp("render_bad.jpg")).exit_code, 2);
  EXPECT_FALSE(std::ifstream(temp("render_bad.png")).good());
}

TEST(Cli, CompareRunsTheEngineAndOcctOnTheSameBoolean) {
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + temp("cmp_box.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make sphere --radius 0.8 --center 1,1,2 -o " + temp("cmp_ball.btx")).exit_code, 0);
  const CliRun c = run_cli("compare difference " + temp("cmp_box.btx") + " " + temp("cmp_ball.btx") + " --json");
  if (!BREP_WITH_OCCT) {
    EXPECT_EQ(c.exit_code, 1);
    return;
  }
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_NE(c.output.find("\"valid\":true"), std::string::npos) << c.output;
  const auto at = c.output.find("\"volume_difference\":");
  ASSERT_NE(at, std::string::npos) << c.output;
  EXPECT_LT(std::abs(std::stod(c.output.substr(at + 20))), 1e-6) << c.output;
}

// The union of disjoint boxes is one solid of two shells, and takes part in the next Boolean.
TEST(Cli, BooleansChainThroughSolidsOfSeveralShells) {
  ASSERT_EQ(run_cli("make box --size 1,1,1 -o " + temp("two_a.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make box --size 1,1,1 --center 3,0,0 -o " + temp("two_b.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("boolean union " + temp("two_a.btx") + " " + temp("two_b.btx") + " -o " + temp("two.btx")).exit_code, 0);
  ASSERT_EQ(run_cli("make box --size 5,0.5,0.5 --center -1,0.25,0.25 -o " + temp("bar.btx")).exit_code, 0);
  const CliRun r = run_cli("boolean difference " + temp("two.btx") + " " + temp("bar.btx") + " -o " + temp("two_cut.btx"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(printed_volume(run_cli("info " + temp("two_cut.btx")).output), 2.0 - 2 * 0.25, 1e-9);
}

TEST(Cli, TrimCutsAFaceByDrawnIslandsAndLakes) {
  ASSERT_EQ(run_cli("make box --size 2,2,2 -o " + temp("trim_box.btx")).exit_code, 0);
  std::remove(temp("no.btx").c_str());
  std::ofstream(temp("loops.txt")) << "# frame, hole, island in the hole\n"
                                      "island polygon 0.1 0.1 0.9 0.1 0.9 0.9 0.1 0.9\n"
                                      "lake circle 0.5 0.5 0.25\n"
                                      "\n"
                                      "island circle 0.5 0.5 0.1\n";
  const CliRun trimmed = run_cli("trim " + temp("trim_box.btx") + " " + temp("loops.txt") + " -o " + temp("trimmed.btx") +
                                 " --json");
  ASSERT_EQ(trimmed.exit_code, 0) << trimmed.output;
  // The box's faces are parametrised by length: the model area is the domain area.
  const double pi = 3.14159265358979323846;
  const double domain = 0.64 - pi * 0.0625 + pi * 0.01;
  const std::size_t at = trimmed.output.find("\"domain_area\":");
  ASSERT_NE(at, std::string::npos) << trimmed.output;
  EXPECT_NEAR(std::stod(trimmed.output.substr(at + 14)), domain, 1e-12);
  const std::size_t area = trimmed.output.find("\"area\":");
  ASSERT_NE(area, std::string::npos) << trimmed.output;
  EXPECT_NEAR(std::stod(trimmed.output.substr(area + 7)), domain, 1e-9);
  const CliRun info = run_cli("info " + temp("trimmed.btx"));
  EXPECT_NE(info.output.find("open shells: 1"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("loops: 3"), std::string::npos) << info.output;
  // Bad drawings name the file and line; nothing is written.
  std::ofstream(temp("crossing.txt")) << "island polygon 0.1 0.1 0.9 0.1 0.9 0.9 0.1 0.9\n"
                                         "lake circle 0.4 0.5 0.2\n"
                                         "lake circle 0.6 0.5 0.2\n";
  const CliRun crossing = run_cli("trim " + temp("trim_box.btx") + " " + temp("crossing.txt") + " -o " + temp("no.btx"));
  EXPECT_EQ(crossing.exit_code, 1);
  EXPECT_NE(crossing.output.find("crossing.txt:2"), std::string::npos) << crossing.output;
  EXPECT_NE(crossing.output.find("crossing.txt:3"), std::string::npos) << crossing.output;
  EXPECT_NE(crossing.output.find("cross each other"), std::string::npos) << crossing.output;
  std::ofstream(temp("typo.txt")) << "island polygon 0.1 0.1 0.9 0.1 0.9\n";
  const CliRun typo = run_cli("trim " + temp("trim_box.btx") + " " + temp("typo.txt") + " -o " + temp("no.btx"));
  EXPECT_EQ(typo.exit_code, 1);
  EXPECT_NE(typo.output.find("typo.txt:1: 5 numbers"), std::string::npos) << typo.output;
  std::ofstream(temp("outside.txt")) << "island circle 0.1 0.5 0.3\n";
  const CliRun outside = run_cli("trim " + temp("trim_box.btx") + " " + temp("outside.txt") + " -o " + temp("no.btx"));
  EXPECT_NE(outside.output.find("outside.txt:1: trim curve 0 leaves the surface's domain"), std::string::npos)
      << outside.output;
  EXPECT_FALSE(std::ifstream(temp("no.btx")).good());
  const CliRun face = run_cli("trim " + temp("trim_box.btx") + " " + temp("loops.txt") + " -o " + temp("no.btx") + " --face 6");
  EXPECT_NE(face.output.find("no face 6; the model has 6 faces"), std::string::npos) << face.output;
  EXPECT_EQ(run_cli("trim " + temp("trim_box.btx") + " -o " + temp("no.btx")).exit_code, 2);
}

TEST(Cli, ConnectJoinsTwoFacesSmoothlyAndRefusesBadTension) {
  const std::string lower = std::string(BREP_EXAMPLES_DATA) + "/connect_lower.btx";
  const std::string upper = std::string(BREP_EXAMPLES_DATA) + "/connect_upper.btx";
  const CliRun c = run_cli("connect " + lower + " " + upper + " -o " + temp("connected.btx") + " --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  auto number = [&](const std::string& key) { return json_number(c.output, key); };
  EXPECT_LE(number("g0_max"), 1e-6) << c.output;
  EXPECT_LE(number("g1_max_degrees"), 0.5) << c.output;
  EXPECT_LE(number("interior_c1"), 1e-9) << c.output;
  // The curves fitted to the faces hold them: neither is deformed, unless asked.
  EXPECT_NE(c.output.find("\"deformed_a\":false,\"deformed_b\":false"), std::string::npos) << c.output;
  EXPECT_EQ(number("displacement_a"), 0.0) << c.output;
  const CliRun deformed = run_cli("connect " + lower + " " + upper + " -o " + temp("deformed.btx") + " --deform always --json");
  ASSERT_EQ(deformed.exit_code, 0) << deformed.output;
  EXPECT_NE(deformed.output.find("\"deformed_a\":true,\"deformed_b\":true"), std::string::npos) << deformed.output;
  EXPECT_GT(json_number(deformed.output, "displacement_a"), 0.0) << deformed.output;
  EXPECT_LE(json_number(deformed.output, "g0_max"), 1e-6) << deformed.output;
  EXPECT_EQ(run_cli("connect " + lower + " " + upper + " -o " + temp("x.btx") + " --deform sometimes").exit_code, 2);
  // The shell itself is checked by tests/connect and tests/oracle; here, that it was written.
  std::ifstream written(temp("connected.btx"));
  std::string first_line;
  EXPECT_TRUE(std::getline(written, first_line) && first_line.rfind("btx", 0) == 0) << first_line;
  EXPECT_EQ(run_cli("connect " + lower + " " + upper + " -o " + temp("x.btx") + " --w1 0").exit_code, 2);
  EXPECT_EQ(run_cli("connect " + lower + " " + upper + " -o " + temp("x.btx") + " --weights 1,2").exit_code, 2);
  const CliRun same = run_cli("connect " + lower + " " + lower + " -o " + temp("x.btx"));
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.output.find("cannot be connected"), std::string::npos) << same.output;
  const CliRun loop = run_cli("connect " + lower + " " + upper + " -o " + temp("x.btx") + " --loop-a 7");
  EXPECT_NE(loop.output.find("no trim loop 7"), std::string::npos) << loop.output;
}

TEST(Cli, ConnectRunsAroundATubeAlongTheEndThatFacesTheOtherFace) {
  // A tube's wall: its loop is both ends and the seam twice; the upper end faces the hole.
  const std::string tube = std::string(BREP_EXAMPLES_DATA) + "/connect_tube.btx";
  const std::string upper = std::string(BREP_EXAMPLES_DATA) + "/connect_upper.btx";
  const CliRun c = run_cli("connect " + tube + " " + upper + " -o " + temp("tube.btx") + " --w1 0.4 --w2 0.4 --json");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  auto number = [&](const std::string& key) { return json_number(c.output, key); };
  EXPECT_LE(number("g0_max"), 1e-7) << c.output;
  EXPECT_LE(number("g1_constraint_degrees"), 1e-6) << c.output;
  EXPECT_LE(number("g1_max_degrees"), 0.5) << c.output;
  EXPECT_LE(number("displacement_a"), 1e-4) << c.output;
  EXPECT_LE(number("trims_moved_a"), 1e-12) << c.output;  // the tube's lower end stays put
  EXPECT_LE(number("trims_moved_b"), 1e-12) << c.output;  // and the sheet's outer frame
  EXPECT_NE(c.output.find("\"warning\":\"\""), std::string::npos) << c.output;  // the guideline holds
  // The shell: the tube below its upper end, the connection, the sheet; open only at the
  // tube's lower end and the sheet's outer loop.
  const CliRun check = run_cli("check " + temp("tube.btx"));
  EXPECT_NE(check.output.find("valid: yes"), std::string::npos) << check.output;
}

}  // namespace

namespace {

// brep stress: the JSON summary's fields, one verdict per case, a failing case reported with
// the command that reproduces it, and usage errors for bad options.
TEST(Cli, StressPrintsItsSummaryAsJsonAndRefusesBadOptions) {
  const CliRun run = run_cli("stress --families nested,point-contact --count 4 --seed 3 --json --no-files --no-occt");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* field : {"\"cases\":4", "\"passed\":", "\"wrong\":", "\"errors\":", "\"crashed\":0",
                            "\"timed_out\":0", "\"families\":", "\"nested\":", "\"point-contact\":", "\"verdicts\":["}) {
    EXPECT_NE(run.output.find(field), std::string::npos) << field << " in " << run.output;
  }
  const CliRun one = run_cli("stress --case 1 --seed 3 --families nested --no-files --no-occt");
  EXPECT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("reproduce: brep stress --seed 3 --case 1 --families nested"), std::string::npos) << one.output;
  const CliRun family = run_cli("stress --families nope");
  EXPECT_EQ(family.exit_code, 2);
  EXPECT_NE(family.output.find("unknown stress family 'nope'"), std::string::npos) << family.output;
  EXPECT_EQ(run_cli("stress --time-limit 0").exit_code, 2);
  const CliRun memory = run_cli("stress --memory-limit -1");
  EXPECT_EQ(memory.exit_code, 2);
  EXPECT_NE(memory.output.find("option '--memory-limit': '-1' is not a size in MiB"), std::string::npos) << memory.output;
}

}  // namespace
