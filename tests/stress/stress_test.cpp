// The stress suite's parts (generator, closed forms, report wire format, process isolation)
// and a fixed-seed run held to the verdicts recorded in tests/stress/data: a case that gets
// worse fails, as does any crash or hang.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "boolean/boolean.hpp"
#include "brep/validity.hpp"
#include "stress/closed_forms.hpp"
#include "stress/isolated_run.hpp"
#include "stress/step_judgement.hpp"
#include "stress/stress_run.hpp"

namespace brep::stress {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StressGenerator, TheSameSeedAndIndexGiveTheSameCaseAndFamiliesComeInTurn) {
  for (int i = 0; i < 2 * kFamilyCount; ++i) {
    const StressCase a = generate_case(7, i), b = generate_case(7, i);
    EXPECT_EQ(a.family, static_cast<Family>(i % kFamilyCount));
    EXPECT_EQ(a.what, b.what);
    EXPECT_EQ(make_arguments(a.first), make_arguments(b.first));
    ASSERT_EQ(a.steps.size(), b.steps.size());
    ASSERT_FALSE(a.steps.empty());
    for (std::size_t k = 0; k < a.steps.size(); ++k) EXPECT_EQ(make_arguments(a.steps[k].tool), make_arguments(b.steps[k].tool));
  }
  EXPECT_NE(make_arguments(generate_case(7, 0).first), make_arguments(generate_case(8, 0).first));
  const std::vector<Family> only{Family::kNested};
  EXPECT_EQ(generate_case(3, 5, only).family, Family::kNested);
  EXPECT_EQ(family_from_string("pole-seam"), Family::kPoleSeam);
  EXPECT_FALSE(family_from_string("pole seam"));
}

TEST(StressGenerator, EveryVariantBuildsValidOperands) {
  // Many indices per family reach every variant; a generator bug (a torus whose tube is wider
  // than its radius, a zero size) would make a primitive refuse its parameters.
  for (int i = 0; i < 30 * kFamilyCount; ++i) {
    const StressCase c = generate_case(11, i);
    SCOPED_TRACE(fmt::format("case {}: {}", i, c.what));
    EXPECT_NO_THROW(make_solid(c.first));
    for (const Step& s : c.steps) EXPECT_NO_THROW(make_solid(s.tool));
    if (c.steps[0].intersection) {
      EXPECT_GE(*c.steps[0].intersection, 0.0);
    }
  }
}

TEST(StressClosedForms, AgreeWithLimitsAndWithNumericIntegration) {
  const double ball = 4.0 / 3.0 * kPi;
  EXPECT_NEAR(ball_lens_volume(1, 1, 0), ball, 1e-15);
  EXPECT_NEAR(ball_lens_volume(1, 0.5, 0.3), ball / 8, 1e-15);  // inside
  EXPECT_EQ(ball_lens_volume(1, 0.5, 1.5), 0.0);
  EXPECT_NEAR(ball_lens_volume(1, 0.7, 1.2), ball_lens_volume(0.7, 1, 1.2), 1e-15);
  EXPECT_NEAR(ball_cap_volume(1, 1), ball / 2, 1e-15);
  EXPECT_NEAR(ball_in_cylinder_volume(1, 1), ball, 1e-15);
  // The lens of two disks and of two balls by slices along the line of centres.
  const double r1 = 1.0, r2 = 0.7, d = 1.2;
  double area = 0.0, volume = 0.0;
  const int n = 200000;
  const double x0 = d - r2, x1 = r1, dx = (x1 - x0) / n;
  for (int k = 0; k < n; ++k) {
    const double x = x0 + (k + 0.5) * dx;
    const double h = std::min(std::sqrt(std::max(0.0, r1 * r1 - x * x)), std::sqrt(std::max(0.0, r2 * r2 - (x - d) * (x - d))));
    area += 2 * h * dx;
    volume += kPi * h * h * dx;
  }
  EXPECT_NEAR(disk_lens_area(r1, r2, d), area, 1e-6);
  EXPECT_NEAR(ball_lens_volume(r1, r2, d), volume, 1e-6);
  const AxisBox a{geom::Vec3(0, 0, 0), geom::Vec3(2, 1, 1)}, b{geom::Vec3(1, 0.5, -1), geom::Vec3(3, 2, 0.5)};
  const auto in = [](const AxisBox& box, const geom::Vec3& p) {
    return (p.array() > box.lo.array()).all() && (p.array() < box.hi.array()).all();
  };
  const double common = grid_volume({a, b}, [&](const geom::Vec3& p) { return in(a, p) && in(b, p); });
  EXPECT_NEAR(common, 1.0 * 0.5 * 0.5, 1e-15);
  EXPECT_NEAR(grid_volume({a, b}, [&](const geom::Vec3& p) { return in(a, p) || in(b, p); }), 2.0 + 4.5 - common, 1e-14);
}

TEST(StressReport, CrossesTheWireUnchanged) {
  CaseReport r;
  degrade(r, Verdict::kError, "step 1 union: the engine failed:\nover two lines");
  degrade(r, Verdict::kWrong, "step 1 intersection: volume 1, closed form 2");
  r.occt_off_closed_form = 2;
  r.occt_contradicts_itself = 1;
  r.files = {"dir/a.btx", "dir/b step.step"};
  OpReport o;
  o.step = 3;
  o.op = boolean::Operation::kDifference;
  o.completed = true;
  o.volume = 1.0 / 3.0;
  o.expected = 0.25;
  o.occt_valid = false;
  o.occt_error = "OCCT: 2 free edges";
  r.ops.push_back(o);
  r.ops.push_back(OpReport{});
  const CaseReport back = decode(encode(r));
  EXPECT_EQ(back.verdict, Verdict::kWrong);
  ASSERT_EQ(back.problems.size(), 2u);
  EXPECT_EQ(back.problems[0], "step 1 union: the engine failed: over two lines");
  EXPECT_EQ(back.files, r.files);
  EXPECT_EQ(back.occt_off_closed_form, 2);
  EXPECT_EQ(back.occt_contradicts_itself, 1);
  ASSERT_EQ(back.ops.size(), 2u);
  EXPECT_EQ(back.ops[0].step, 3);
  EXPECT_EQ(back.ops[0].op, boolean::Operation::kDifference);
  EXPECT_EQ(back.ops[0].volume, 1.0 / 3.0);
  EXPECT_EQ(back.ops[0].expected, 0.25);
  EXPECT_EQ(back.ops[0].occt_valid, false);
  EXPECT_FALSE(back.ops[0].occt_volume);
  EXPECT_EQ(back.ops[0].occt_error, "OCCT: 2 free edges");
  EXPECT_FALSE(back.ops[1].completed);
  EXPECT_FALSE(back.ops[1].occt_valid);
  EXPECT_THROW(decode("verdict 4\nop 1 2"), Error);
  EXPECT_THROW(decode(""), Error);
}

// A step whose operands have volumes 1 and 0.5 overlapping by 0.25: union 1.25,
// intersection 0.25, difference 0.75 by the engine; OCCT's volumes as given.
std::vector<OpReport> step_reports(double occt_union, double occt_intersection, double occt_difference) {
  std::vector<OpReport> ops(3);
  const double engine[3] = {1.25, 0.25, 0.75}, occt[3] = {occt_union, occt_intersection, occt_difference};
  for (int j = 0; j < 3; ++j) {
    ops[j].op = static_cast<boolean::Operation>(j);
    ops[j].completed = true;
    ops[j].volume = engine[j];
    ops[j].occt_volume = occt[j];
    ops[j].occt_valid = true;
  }
  return ops;
}

TEST(StressJudgement, OcctContradictingItselfIsNotHeldAgainstTheEngine) {
  const StepScale scale{.first_volume = 1.0, .second_volume = 0.5, .agreement = 1e-6, .occt_band = 0.0};
  CaseReport agree;
  EXPECT_TRUE(judge_step(agree, step_reports(1.25, 0.25, 0.75), scale));
  EXPECT_EQ(agree.occt_contradicts_itself, 0);
  // OCCT's difference is A itself while its union and intersection say 0.25 overlaps.
  CaseReport contradicted;
  EXPECT_TRUE(judge_step(contradicted, step_reports(1.25, 0.25, 1.0), scale));
  EXPECT_EQ(contradicted.verdict, Verdict::kPassed);
  EXPECT_EQ(contradicted.occt_contradicts_itself, 1);
  // OCCT's intersection failed; its union still says 0.25 overlaps.
  std::vector<OpReport> one_failed = step_reports(1.25, 0.25, 1.0);
  one_failed[1].occt_volume.reset();
  CaseReport with_two;
  EXPECT_TRUE(judge_step(with_two, one_failed, scale));
  EXPECT_EQ(with_two.occt_contradicts_itself, 1);
  // Only the one volume from OCCT: nothing to contradict.
  std::vector<OpReport> alone = step_reports(1.25, 0.25, 1.0);
  alone[0].occt_volume.reset(), alone[1].occt_volume.reset();
  CaseReport single;
  EXPECT_FALSE(judge_step(single, alone, scale));
  EXPECT_EQ(single.verdict, Verdict::kWrong);
  // Two of OCCT's volumes off the engine's: nothing says which is right.
  CaseReport two_off;
  EXPECT_FALSE(judge_step(two_off, step_reports(1.25, 0.3, 1.0), scale));
  EXPECT_EQ(two_off.verdict, Verdict::kWrong);
  EXPECT_EQ(two_off.occt_contradicts_itself, 0);
  // The engine inconsistent: its difference is off OCCT's and its own other two.
  std::vector<OpReport> inconsistent = step_reports(1.25, 0.25, 1.0);
  inconsistent[2].volume = 0.8;
  CaseReport wrong;
  EXPECT_FALSE(judge_step(wrong, inconsistent, scale));
  EXPECT_EQ(wrong.verdict, Verdict::kWrong);
  EXPECT_EQ(wrong.occt_contradicts_itself, 0);
  // A closed form decides over OCCT.
  std::vector<OpReport> closed = step_reports(1.25, 0.25, 0.75);
  for (OpReport& o : closed) o.expected = o.volume;
  closed[0].occt_volume = 1.3;
  CaseReport by_closed_form;
  EXPECT_TRUE(judge_step(by_closed_form, closed, scale));
  EXPECT_EQ(by_closed_form.occt_off_closed_form, 1);
}

TEST(StressIsolation, ACrashOrAHangEndsTheChildNotTheCaller) {
  const IsolatedResult fine = run_isolated([] { return std::string("done"); }, 30);
  EXPECT_EQ(fine.end, IsolatedResult::End::kFinished);
  EXPECT_EQ(fine.output, "done");
  const IsolatedResult crash = run_isolated(
      []() -> std::string {
        std::fputs("about to abort\n", stderr);
        std::abort();
      },
      30);
  EXPECT_EQ(crash.end, IsolatedResult::End::kCrashed);
  EXPECT_NE(crash.detail.find(fmt::format("signal {}", SIGABRT)), std::string::npos) << crash.detail;
  EXPECT_NE(crash.detail.find("about to abort"), std::string::npos) << crash.detail;
  const IsolatedResult thrown = run_isolated([]() -> std::string { throw std::runtime_error("no"); }, 30);
  EXPECT_EQ(thrown.end, IsolatedResult::End::kCrashed);
  EXPECT_NE(thrown.detail.find("uncaught exception: no"), std::string::npos) << thrown.detail;
  const IsolatedResult hang = run_isolated(
      []() -> std::string {
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      },
      0.5);
  EXPECT_EQ(hang.end, IsolatedResult::End::kTimedOut);
}

// Failures the stress run found, fixed, and kept as named regressions: each case is run
// as `brep stress --seed S --case K` runs it (closed forms, both validity checks,
// inclusion-exclusion, OCCT) and must pass. The variant is asserted too, so that a change of
// the generator, which would make (seed, index) another case, is noticed.
// The verdict of case (seed, index), which must be `variant`, and its problems; `message`, when
// given, must be part of one of them (the error that ends the case names what went wrong).
void expect_verdict(std::uint64_t seed, int index, const std::string& variant, Verdict expected,
                    const std::string& message = {}, bool with_occt = true) {
  const StressCase c = generate_case(seed, index);
  ASSERT_EQ(c.what, variant) << "the generator changed: find the variant again with brep stress";
  RunOptions options;
  options.time_limit = 60.0;
  options.compare_with_occt = with_occt;
  const CaseReport r = run_case(c, options);
  StressOptions run;
  run.seed = seed;
  EXPECT_EQ(r.verdict, expected) << reproduce_command(run, index);
  bool named = message.empty();
  for (const std::string& p : r.problems) {
    named |= !message.empty() && p.find(message) != std::string::npos;
    if (expected == Verdict::kPassed) ADD_FAILURE() << p;
  }
  EXPECT_TRUE(named) << "no problem says '" << message << "'";
}

void expect_passes(std::uint64_t seed, int index, const std::string& variant) {
  expect_verdict(seed, index, variant, Verdict::kPassed);
}

// The same by the engine's own checks (closed forms, validity, inclusion-exclusion), for a long
// chain whose OCCT Booleans and checks would take most of a minute.
void expect_passes_without_occt(std::uint64_t seed, int index, const std::string& variant) {
  expect_verdict(seed, index, variant, Verdict::kPassed, {}, false);
}

// A cut a hair longer than the tangent line it ends (it crossed the cap circle 7e-9 from its
// end) left loops that coincided.
TEST(StressRegressions, ACylinderInsideABoxTouchingAFaceAlongALine) {
  expect_passes(1, 13, "a cylinder inside a box touching a face along a line");
}

// A - B kept A's face on both sides of B's footprint: two loops along one curve.
TEST(StressRegressions, ABoxStandingOnPartOfABoxFace) { expect_passes(1, 14, "a box standing on part of a box face"); }

// SSI traced the cylinder's foot circle twice (two seeds on the domain boundary): the repeated
// cut left the box face's hole without a twin.
TEST(StressRegressions, ACylinderStandingOnABoxFace) { expect_passes(1, 58, "a cylinder standing on a box face"); }

// The cap's circle crosses the sphere's seam near a pole, where the domain's half-lens is far
// thinner in v than in u: the point that classified it was picked across it, outside.
TEST(StressRegressions, ASphereSunkIntoABoxFaceNearItsSeamAndPole) {
  expect_passes(1, 17, "a sphere sunk into a box face overlapping by 0.0001");
}

// At a size of 1.5e-3, crossings merged within ten tolerances left gaps above the tolerance.
TEST(StressRegressions, ACylinderThroughABlobAtAMillimetreScale) {
  expect_passes(1, 9, "cylinder and blob in general position, scaled by 0.00151");
}

// The cone cuts the wall along its base circle twice, by its cap and by its side: once.
TEST(StressRegressions, AConesBaseCircleOnACylindersWall) { expect_passes(1, 2, "a cone's base circle on a cylinder's side"); }

// A - B cut the plate in two, and both pieces were one patch of the top face with two islands:
// exported as one face of one shell, which OCCT calls not connected. One patch per island now.
TEST(StressRegressions, APlateCutInTwoIsTwoSolids) { expect_passes(2, 42, "thin plates crossing, 0.055 thick"); }

// The same blob twice: SSI searched the coincident surfaces piece by piece and marched along
// them until the points repeated. The same surface twice is one coincident region now.
TEST(StressRegressions, IdenticalBlobs) { expect_passes(2, 3, "identical blobs"); }

// The torus touches the cylinder's wall along the cap circle, which is also the torus's seam:
// B's foot point stuck on the seam made the tangent curve jagged by 1e-5, a corrector landed
// across the seam and the fit broke; one trace stopped short at the seam and a second copy
// a sliver away cut the wall twice.
TEST(StressRegressions, ATorusWhoseEquatorIsACylindersCapEdge) {
  expect_passes(2, 24, "a torus whose equator is a cylinder's cap edge");
}

// The line where the cylinders touch was cut a few ulps from a knot of the cap circle: a span
// of 1e-15 that OCCT refuses ("Knots interval values too close"). Splits snap to knots now.
TEST(StressRegressions, ACylinderTouchingTheInsideOfACylinder) {
  expect_passes(2, 90, "a cylinder touching the inside of a cylinder along a line");
}

// Two planes meeting along a box edge: the marcher took a rate of 1e-16 across the edge for
// leaving the domain and stopped part way, so one line was two overlapping branches.
TEST(StressRegressions, BoxesOverlappingWithCoplanarFaces) {
  expect_passes(2, 36, "boxes overlapping with coplanar faces");
  expect_passes(2, 26, "boxes overlapping along four edges");
}

// The wall's face point was taken 3e-6 from the line where the cylinders touch, where the
// other wall is within the tolerance: "on" it, so the union dropped the wall. Face points are
// taken clear of every curve by a margin where one exists.
TEST(StressRegressions, ParallelCylindersTouchingAlongALine) {
  expect_passes(2, 68, "parallel cylinders touching along a line");
}

// The spheres touch at a point: the tangent trace from it went nowhere, and its two equal
// points left one after the repeats were dropped, too few to fit. It is a contact point.
TEST(StressRegressions, ASphereTouchingTheInsideOfASphere) {
  expect_passes(2, 23, "a sphere touching the inside of a sphere at a point");
}

// The standing box's face has a corner on the other face's edge: the pieces there partly
// coincide, and the pair search split the small side on and on (400000 pairs) instead of the
// large one. Pieces below the regions' resolution are not split again.
TEST(StressRegressions, ABoxCornerOnTheEdgeOfAFaceItStandsOn) {
  expect_passes(2, 47, "a box standing on part of a box face");
  expect_passes(2, 21, "ten Booleans of boxes on a quarter-unit grid");
}

// Faces 0.1x the tolerance apart: B's side face stops 1e-8 short of A's top, its line there
// lay just past the side's untrimmed domain, SSI never saw it and the top was dropped whole.
// Transversal planes are intersected a little past their edges now, and what SSI finds
// there pressed onto the edge.
TEST(StressRegressions, BoxesWithTopFacesATenthOfTheToleranceApart) {
  expect_passes(2, 60, "boxes with top faces 0.1x the tolerance apart");
  // Widening pairs that meet anyway changed their cuts and opened this union.
  expect_passes(2, 83, "boxes overlapping by 9.6e-06");
}

// B's foot point was searched once where it needs twice (local_foot stops at its bound):
// the tangent line's fit and the contact point's trace failed.
TEST(StressRegressions, ATangentLineAndAnInnerContactNeedTheSharpenedFoot) {
  expect_passes(2, 13, "parallel cylinders touching along a line");
  expect_passes(2, 45, "a sphere touching the inside of a sphere at a point");
}

// Concentric spheres 1e-7 apart at a tolerance of 1e-7 (radii 9.9999999995e-8 apart): SSI
// called them one surface, and each sphere's face point fell on its own side of the fence by
// rounding: the small one's "on" the large one (kept, A's), the large one's "outside" the small
// one (kept too). The union was both spheres, twice the volume, a result valid but wrong. A
// face point off the other solid yet within the offset reach of a parallel face of it is on the
// fence now, and the operation runs again at twice the tolerance.
TEST(StressRegressions, ConcentricSpheresOneToleranceApart) {
  expect_passes(14, 60, "concentric spheres, radii 1x the tolerance apart");
}

// Concentric spheres 1e-8 apart: SSI marched along the coincidence until the time ran out.
// Surfaces within the tolerance of each other everywhere are one now (Boolean.ConcentricSpheres...).
TEST(StressRegressions, ConcentricSpheresATenthOfTheToleranceApart) {
  expect_passes(2, 49, "concentric spheres, radii 0.1x the tolerance apart");
}

// Coaxial cylinders a tenth of a tolerance apart and concentric spheres one tolerance apart:
// SSI had run out of time along the near-coincidence (Boolean.CoaxialCylindersTenAndATenth...,
// Boolean.ConcentricSpheresOneToleranceApart...).
TEST(StressRegressions, NearCoincidentCurvedFacesEndInTime) {
  expect_passes(1, 5, "coaxial cylinders, radii 0.1x the tolerance apart");
  expect_passes(1, 16, "concentric spheres, radii 1x the tolerance apart");
}

// A box face through a sphere's seam meridian and both poles: the branch's seam points came out
// on either copy of the seam and its pole points at any longitude, and the fit strayed
// (SsiTest.APlaneThroughASpheresSeamAndPolesGivesTwoMeridians).
TEST(StressRegressions, ABoxFaceThroughASpheresSeamAndPoles) {
  expect_passes(1, 19, "a box face through a sphere's seam and poles");
  expect_passes(2, 41, "a box face through a sphere's seam and poles");
}

// Parallel cylinders touching along a line that lies exactly on one's seam: the tangent
// branch's ends stopped short of the boundaries it was flagged on (at B's end the correction
// started from beyond B's domain, where its clamped foot gave the edge constraint no slope; at
// A's end the branch runs along A's seam edge and that edge, not the top one, was taken as the
// one the step crossed), and the cut along the seam left 4.6e-7 seam slivers
// (SsiTest.ATangentLineAlongASeamEndsOnTheBoundaries).
TEST(StressRegressions, ParallelCylindersTouchingAlongASeam) {
  expect_passes(3, 2, "parallel cylinders touching along a line");
}

// Parallel cylinders overlapping by a hair (3.9e-6, 8.3e-6, 4e-6): the walls cross at a
// shallow angle (4e-3 rad), and where the cap's intersection with the other wall ends on the
// cap's rim, the pcurves' crossing slid 1.2e-6 along the rim (their fit error over the sine),
// while the walls' own cut ended on it where the rim is crossed square: the rim was split
// twice, beyond the vertex reach, and a face of the wall had no room for a point. The ends are
// the common points of the three surfaces now
// (SsiTest.ThreeSurfacesMeetAtTheirCommonPointWhereTwoOfThemCrossAtAShallowAngle).
TEST(StressRegressions, ParallelCylindersOverlappingByAHair) {
  expect_passes(1, 6, "parallel cylinders overlapping by 3.9e-06");
  expect_passes(3, 61, "parallel cylinders overlapping by 8.3e-06");
  expect_passes(3, 83, "parallel cylinders overlapping by 4e-06");
}

// Ten Booleans of boxes: the seventh result has an edge ending inside another of its faces'
// edges (a solid that is not manifold along a line), so on the next box's top face one cut
// ended inside another, which was not split there: the ending cut dangled, was pruned, and the
// union lost a face (Arrangement.ACutEndingInsideAnotherSplitsItThere).
TEST(StressRegressions, ABoxChainWithACutEndingInsideAnother) {
  expect_passes(4, 109, "ten Booleans of boxes on a quarter-unit grid");
}

// Ten Booleans of boxes: the ninth difference leaves a face whose hole touches its boundary
// at a corner, one trim loop through that vertex twice, which OCCT's check called
// unorientable (and its reading of the file back lost the hole). Exported as two wires
// touching there (BooleanOracle.AHoleTouchingAFacesBoundaryAtACornerIsValidForOcctAndReadsBack).
TEST(StressRegressions, ABoxChainWithAHoleTouchingAFacesBoundary) {
  expect_passes(4, 76, "ten Booleans of boxes on a quarter-unit grid");
}

// Ten Booleans of boxes in a turned frame: a face of the fourth box lay on a face of the
// running result, facing it, overlapping in a corner a quarter of the face wide: SSI traced a
// tangent curve zigzagging through the common region, which split the face into slivers
// (SsiTest.PlanesInOnePlaneOverlappingInACornerShareARegionAndNoCurve).
TEST(StressRegressions, ABoxChainWithFacesOnFacesOverlappingInACorner) {
  expect_passes(5, 32, "ten Booleans of boxes on a quarter-unit grid");
}

// Ten Booleans of boxes: two faces of the running result met along an edge lying in a face of
// the next box, and both cut that face along the edge and on beyond it; a third cut ended on
// the shared stretch, and the arrangement's walk left a curve unclosed
// (Arrangement.CutsOverlappingOnAStretchAreOneCurveThere).
TEST(StressRegressions, ABoxChainWithTwoCutsAlongOneEdge) {
  expect_passes(6, 10, "ten Booleans of boxes on a quarter-unit grid");
}

// A sphere inscribed in a cylinder: the circle of tangent contact was fitted 3.8e-7 from the
// surfaces, past the vertex reach (3e-7). A branch that cannot be fitted within the reach
// makes the operation run again at twice the tolerance, like any result not valid at it.
TEST(StressRegressions, ASphereInscribedInACylinderFittedAtTwiceTheTolerance) {
  expect_passes(6, 90, "a sphere inscribed in a cylinder (a circle of contact)");
}

// Spheres overlapping by 1.3e-6: OCCT's intersection ran 106 s past its 10 s limit (it checks
// its deadline only at progress points), and the case was killed as if the engine had hung.
// OCCT runs in a process of its own now, stopped after 1.5 times its limit and recorded.
TEST(StressRegressions, SpheresOverlappingByAHairWhereOcctHangs) {
  expect_passes(5, 72, "spheres overlapping by 1.3e-06");
}

// Spheres overlapping at a scale of 557 (a thousand units across): SSI's point and fitting
// tolerances are fractions of the pair's size (the fit's 1e-9 x 2000), beyond the Boolean's
// vertex reach (3e-7), and a branch could not be fitted within it. They are fractions of the
// Boolean's tolerance at such scales.
TEST(StressRegressions, SpheresAThousandUnitsAcross) { expect_passes(4, 31, "spheres overlapping, scaled by 557"); }

// Overlaps of ten and twenty tolerances: the short cut across the overlap was no longer than
// the vertex reach (then ten tolerances) and closed on itself, and no face point fitted in the
// sliver. Ends within three tolerances are one vertex now, and slivers a few parametric
// tolerances wide are searched finely for a face point.
TEST(StressRegressions, BoxesOverlappingByTenTolerances) {
  expect_passes(2, 27, "boxes side by side overlapping by 10x the tolerance");
  expect_passes(2, 38, "boxes side by side overlapping by 10x the tolerance");
  expect_passes(2, 50, "boxes overlapping by 2e-06");
}

// A cone's side cut by six faces of a ten-Boolean result: two cut ends near the apex were
// 2.5e-7 apart in u but a hair apart in 3D, and the chain of cuts fell apart. Ends that are one
// point in 3D and near in the domain are one vertex.
TEST(StressRegressions, CutEndsNearAConesApexMeet) {
  expect_passes(2, 76, "ten Booleans of primitives of every kind");
}

// Faces exactly one tolerance apart (boxes with top faces, or sides, overlapping or apart by
// 1x): at the tolerance the result's twins came out a tolerance apart, at the limit of its
// validity. The operation runs again at twice the tolerance, where they are one (valid,
// volumes within 1e-6 of the closed forms); without that growth it is a clear error.
TEST(StressRegressions, FacesOneToleranceApartMakeAResultAtTwiceTheTolerance) {
  expect_passes(2, 71, "boxes with top faces 1x the tolerance apart");
  expect_passes(2, 82, "boxes side by side overlapping by 1x the tolerance");
  expect_passes(2, 93, "boxes side by side apart by 1x the tolerance");
  const StressCase c = generate_case(2, 82);
  const Solid a = make_solid(c.first, Tolerance{c.tolerance}), b = make_solid(c.steps[0].tool, Tolerance{c.tolerance});
  boolean::BooleanOptions options;
  options.tolerance = c.tolerance;
  boolean::BooleanStats stats;
  const Model grown = boolean::combine(boolean::Operation::kUnion, a, b, options, &stats);
  EXPECT_EQ(grown.tolerance, 2.0 * c.tolerance);
  EXPECT_EQ(stats.tolerance, grown.tolerance);
  ASSERT_EQ(grown.solids.size(), 1u);
  EXPECT_TRUE(check(grown.solids[0], Tolerance{grown.tolerance}).empty());
  options.max_tolerance_growth = 1.0;
  try {
    boolean::combine(boolean::Operation::kUnion, a, b, options);
    ADD_FAILURE() << "a valid union at the tolerance itself";
  } catch (const Error& e) {
    // Either the result's twins a tolerance apart, or (found first) the faces themselves.
    const std::string what = e.what();
    EXPECT_TRUE(what.find("the result is not valid") != std::string::npos ||
                what.find("neither one face nor two") != std::string::npos)
        << what;
  }
  options.max_tolerance_growth = 0.5;
  EXPECT_THROW(boolean::combine(boolean::Operation::kUnion, a, b, options), Error);
}

// Coaxial cylinders of one radius: each cap's circle on the other's wall came out of SSI in
// pieces that stopped short of where the circle touches the cap's square, and the union was
// open. (Boolean.CoaxialCylindersOfOneRadius has the closed forms.)
TEST(StressRegressions, CoaxialCylindersOfOneRadius) {
  expect_passes(2, 14, "coaxial cylinders of one radius");
  expect_passes(2, 102, "coaxial cylinders of one radius");
}

// Ten Booleans of primitives of every kind. Step 6: a torus curve crosses the rim of a plane
// cap twice, 0.1 apart along the rim, and the second crossing was lost (Newton from a pair of
// pieces settled on the first, outside them): a face of one segment with no point inside
// (CurveIntersection.ACrossingNewtonLeavesThePairForIsNotLost). Step 10: a box's face crossing
// a face of the running result near that face's edge, facing it at one sample only, was taken
// for an offset 1.5e-3 away and its cut lost (SsiTest.AFaceCrossingAPlaneNearItsEdgeIsNoOffset).
TEST(StressRegressions, ATorusCurveCrossingACapsRimTwiceAndAFaceCrossingNearAnEdge) {
  expect_passes_without_occt(10, 21, "ten Booleans of primitives of every kind");
}

// Ten Booleans of primitives of every kind; step 6's union (a part with a void, and a sphere)
// exported valid, but BRepCheck_Solid's one-point classification took the void's point for
// OUT of the outer shell, which every ray from it crosses once, and points 0.03 away for IN:
// the export now starts the void at a face whose point OCCT judges right
// (Export.AVoidIsStartedWhereOcctsCheckClassifiesItRight, on that union kept as test data), and
// the oracle sets the verdict aside when rays confirm the nesting
// (Export.AVoidInsideItsSolidIsValidAndOneOutsideIsNot keeps it where they do not).
TEST(StressRegressions, AVoidsPointOcctsClassifierMisjudges) {
  expect_passes(26, 43, "ten Booleans of primitives of every kind");
}

// A cylinder and a cone scaled to a part 3e-3 across (0.00312), every operation open: the
// cone's base circle crossed by the cylinder's curve twice 9e-4 apart, and the trims' curve
// intersection, whose floor was a thousand tolerances (1e-4) whatever the curves' size, took
// the two crossings for one (CurveIntersection.TwoCrossingsOfASmallCircleAreTwo).
TEST(StressRegressions, ACylinderAndAConeScaledToAPartAFewThousandTolerancesAcross) {
  expect_passes(26, 53, "cylinder and cone in general position, scaled by 0.00312");
}

// Coaxial cylinders whose radii are ten tolerances apart, seams on one ray: the union's cap
// rings were valid and on the closed form, but OCCT's BRepCheck called a ring's wires
// mis-nested (InvalidImbricationOfWires) and its STEP reader flipped one. Each circle's
// middle, the point OCCT's nesting check classifies, lay 1e-6 from the other circle's quarter
// knot, which OCCT's classifier calls ON; the export now starts such wires elsewhere or cuts
// their edge (io_step/wire_starts, BooleanOracle.ARingTenTolerancesWideIsValidForOcct).
TEST(StressRegressions, ARingWhoseCirclesMiddlesLieOnEachOthersKnots) {
  expect_passes(37, 27, "coaxial cylinders, radii 10x the tolerance apart");
}

// Ten Booleans of primitives of every kind; step 7's difference left a piece 2e-4 across that
// touches the rest at three points. Its volume (5.8e-13) came out at -1.3e-11: the area
// integrals ran from the domain's edge across its spheres and boxes of radius 1, and their
// cancellation lost the sign. Taken for a void, it went into the big solid, whose OCCT check
// said EnclosedRegion (two outer shells). The integrals now start at the trimmed region's edge
// (MassProperties.ATinyShellOfLargeSurfacesHasItsVolume), the piece is a solid of its own, and
// the engine's check counts outer shells (Validity.ASolidHasOneOuterShellAndTheRestVoids).
TEST(StressRegressions, ATinyPieceTouchingTheRestAtPointsIsASolidOfItsOwn) {
  expect_passes(38, 98, "ten Booleans of primitives of every kind");
}

// The run CI makes: seed 1, three cases per family, against the verdicts recorded when the
// suite was last brought up to date (tests/stress/data/seed1_verdicts.txt). The current
// verdicts are written to the working directory as seed1_verdicts.txt for updating it.
TEST(StressRun, AFixedSeedRunIsNoWorseThanRecorded) {
  std::ifstream recorded_file(std::string(BREP_STRESS_DATA) + "/seed1_verdicts.txt");
  ASSERT_TRUE(recorded_file) << "missing " << BREP_STRESS_DATA << "/seed1_verdicts.txt";
  std::map<int, std::string> recorded;
  for (std::string line; std::getline(recorded_file, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    int index = 0;
    std::string family, verdict;
    in >> index >> family >> verdict;  // "12 nested passed: what" or "12 nested timed out: what"
    if (!verdict.empty() && verdict.back() == ':') verdict.pop_back();
    if (verdict == "timed") verdict = "timed out";
    recorded[index] = verdict;
  }
  StressOptions options;
  options.seed = 1;
  options.count = 3 * kFamilyCount;
  options.run.time_limit = 6.0;  // a Boolean that runs longer ends in an error (the slowest passing one: 0.9 s)
  options.failure_dir.clear();
  const StressSummary s = run_stress(options);
  ASSERT_EQ(s.verdicts.size(), static_cast<std::size_t>(options.count));
  std::ofstream now("seed1_verdicts.txt");
  now << "# case family verdict: what (brep stress --seed 1 --count " << options.count << ")\n";
  const auto rank = [](const std::string& v) {
    for (const Verdict x : {Verdict::kCrashed, Verdict::kTimedOut, Verdict::kWrong, Verdict::kError, Verdict::kPassed}) {
      if (to_string(x) == v) return static_cast<int>(x);
    }
    return -1;
  };
  int better = 0;
  for (int i = 0; i < options.count; ++i) {
    const StressCase c = generate_case(options.seed, i);
    const std::string v(to_string(s.verdicts[static_cast<std::size_t>(i)]));
    now << fmt::format("{} {} {}: {}\n", i, to_string(c.family), v, c.what);
    ASSERT_TRUE(recorded.count(i)) << "case " << i << " is not recorded";
    const int was = rank(recorded[i]), is = rank(v);
    ASSERT_GE(was, 0) << "case " << i << ": unknown recorded verdict '" << recorded[i] << "'";
    if (is < was) {
      std::string why;
      for (const CaseOutcome& o : s.reported) {
        if (o.c.index != i) continue;
        for (const std::string& p : o.report.problems) why += "\n  " + p;
      }
      ADD_FAILURE() << fmt::format("case {} ({}: {}) was {}, now {}; reproduce: {}{}", i, to_string(c.family), c.what,
                                   recorded[i], v, reproduce_command(options, i), why);
    }
    if (is > was) ++better;
  }
  EXPECT_EQ(s.total.crashed, 0);
  EXPECT_EQ(s.total.timed_out, 0);
  if (better > 0) std::cout << better << " cases are better than recorded: update tests/stress/data/seed1_verdicts.txt\n";
}

}  // namespace
}  // namespace brep::stress
