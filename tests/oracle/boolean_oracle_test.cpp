// Boolean results against OCCT: the engine's result exported to OCCT is valid with no free
// edges, and its volume agrees with BRepAlgoAPI's on the same (exactly converted) inputs.

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "boolean/boolean.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "brep/validity.hpp"
#include "io_step/export.hpp"
#include "io_step/import.hpp"
#include "io_step/oracle.hpp"
#include "tests/oracle/samples.hpp"

namespace brep {
namespace {

using geom::Vec3;

double volume(const Model& m) {
  double v = 0.0;
  for (const Solid& s : m.solids) v += mass_properties(s).volume;
  return v;
}

TEST(BooleanOracle, ResultsAreValidForOcctAndAgreeWithItsVolumes) {
  struct Pair {
    const char* name;
    Solid a, b;
  };
  const std::vector<Pair> pairs{
      {"rotated boxes", make_box(Vec3(2, 2, 2)),
       make_box(Vec3(2, 2, 2), Placement{Vec3(1, 0.3, 0.2), Vec3(1, 1, 1).normalized(), Vec3(1, -1, 0).normalized()})},
      {"sphere / cylinder", make_sphere(1.0), make_cylinder(0.5, 3.0, Placement{Vec3(0.2, 0.1, -1.5)})},
      {"perpendicular cylinders", make_cylinder(1.0, 4.0, Placement{Vec3(0, 0, -2)}),
       make_cylinder(0.5, 4.0, Placement{Vec3(-2, 0, 0), Vec3::UnitX(), Vec3::UnitY()})},
      {"torus / box", make_torus(2.0, 0.5), make_box(Vec3(3, 3, 3), Placement{Vec3(0, 0, -1)})},
      {"coplanar boxes", make_box(Vec3(2, 2, 1)), make_box(Vec3(2, 2, 1), Placement{Vec3(1, 1, 0)})},
      {"cylinder through the poles", make_sphere(1.0), make_cylinder(0.3, 4.0, Placement{Vec3(0, 0, -2)})},
  };
  const io::OracleOperation ops[3] = {io::OracleOperation::kUnion, io::OracleOperation::kIntersection,
                                      io::OracleOperation::kDifference};
  for (const Pair& p : pairs) {
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE(fmt::format("{} {}", p.name, boolean::to_string(static_cast<boolean::Operation>(k))));
      const Model ours = boolean::combine(static_cast<boolean::Operation>(k), p.a, p.b);
      const io::OracleCheck check = io::oracle_check(ours);
      EXPECT_TRUE(check.valid);
      for (const std::string& problem : check.problems) ADD_FAILURE() << problem;
      EXPECT_EQ(check.free_edges, 0);
      const Model theirs = io::oracle_boolean(ops[k], p.a, p.b, 1e-7);
      const double v = volume(ours), w = volume(theirs);
      EXPECT_NEAR(v, w, 1e-6 * std::max(1.0, std::abs(w)));
      ASSERT_EQ(check.solids.size(), 1u);
      EXPECT_NEAR(check.solids[0].volume, v, 1e-6 * std::max(1.0, std::abs(v)));
    }
  }
}

// Found by `brep stress` (point-contact and nested families): a result of several shells was
// exported as one OCCT shell, which BRepCheck calls not connected. Solids touching at a point
// are two solids; a box with a ball taken out is one solid of two shells.
TEST(BooleanOracle, TouchingSolidsAndHollowResultsAreValidShellsForOcct) {
  const Solid a = make_sphere(1.0), b = make_sphere(0.5, Placement{Vec3(0, 0, 1.5)});
  const Model touching = boolean::combine(boolean::Operation::kUnion, a, b);
  ASSERT_EQ(touching.solids.size(), 2u);
  const Model hollow =
      boolean::combine(boolean::Operation::kDifference, make_box(Vec3(3, 3, 3)), make_sphere(1.0, Placement{Vec3(1.5, 1.5, 1.5)}));
  ASSERT_EQ(hollow.solids.size(), 1u);
  for (const Model* m : {&touching, &hollow}) {
    const io::OracleCheck check = io::oracle_check(*m);
    EXPECT_TRUE(check.valid);
    for (const std::string& problem : check.problems) ADD_FAILURE() << problem;
    EXPECT_EQ(check.free_edges, 0);
    ASSERT_EQ(check.solids.size(), m->solids.size());
    for (std::size_t k = 0; k < m->solids.size(); ++k) {
      EXPECT_NEAR(check.solids[k].volume, mass_properties(m->solids[k]).volume, 1e-6);
    }
  }
  EXPECT_NEAR(volume(hollow), 27.0 - 4.0 / 3.0 * std::acos(-1.0), 1e-9 * 27.0);
}

// Coaxial cylinders whose radii are ten tolerances apart (`brep stress` seed 2, case 104, and
// seed 37, case 27): the union's and the difference's cap rings are 1e-6 wide between
// concentric B-spline circles, which OCCT's wire classification (sampling each pcurve a few
// times per knot span) could not tell apart: BRepCheck refused them
// (InvalidImbricationOfWires). The exported pcurves are refined where loops run that close.
// With the seams on one ray (and half a turn apart), each circle's middle, the point OCCT's
// nesting check classifies, lies next to the other circle's quarter knot (or its vertex), where
// OCCT's classifier answers ON: such wires are started elsewhere, or their edge cut in two
// (io_step/wire_starts). A radian apart, nothing needs to move.
TEST(BooleanOracle, ARingTenTolerancesWideIsValidForOcct) {
  const double r = 0.5, R = 0.5 + 1e-6, pi = std::acos(-1.0);
  const Solid wide = make_cylinder(R, 1.0);
  const double ring = pi * (R * R - r * r);
  const double exact[3] = {2 * pi * r * r + ring, pi * r * r, ring};
  for (const double seams : {0.0, 1.0, pi}) {
    const Solid tall =
        make_cylinder(r, 2.0, Placement{Vec3(0, 0, -0.5), Vec3::UnitZ(), Vec3(std::cos(seams), std::sin(seams), 0)});
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE(fmt::format("{}, seams {} rad apart", boolean::to_string(static_cast<boolean::Operation>(k)), seams));
      const Model ours = boolean::combine(static_cast<boolean::Operation>(k), wide, tall);
      const io::OracleCheck check = io::oracle_check(ours);
      EXPECT_TRUE(check.valid);
      for (const std::string& problem : check.problems) ADD_FAILURE() << problem;
      EXPECT_EQ(check.free_edges, 0);
      ASSERT_EQ(check.solids.size(), 1u);
      EXPECT_NEAR(check.solids[0].volume, exact[k], 1e-6 * exact[0]);
      EXPECT_NEAR(volume(ours), exact[k], 2 * pi * r * 3e-7);
      // OCCT's STEP reader, which reorients wires by the same classification, keeps them.
      const std::string path = ::testing::TempDir() + "/ring.step";
      io::export_model(path, ours);
      const Model back = io::import_model(path);
      ASSERT_EQ(back.solids.size(), 1u);
      for (const Defect& d : brep::check(back.solids[0])) ADD_FAILURE() << d.message;
      EXPECT_NEAR(volume(back), exact[k], 1e-6 * exact[0]);
    }
  }
}

// Found by `brep stress` (seed 4 case 76, ten Booleans of boxes): a hole that touches the
// face's boundary at a corner is one trim loop through that vertex twice, which OCCT's
// BRepCheck calls unorientable and its wire explorer misreads when the file is read back (the
// face lost its hole). It is exported as two wires touching at the vertex. An L-shaped block
// (a unit cube less a notch) with a slot cut down from the top, the slot's corner on the
// notch's inner edge: the top face is an L with a hole at its inner corner.
TEST(BooleanOracle, AHoleTouchingAFacesBoundaryAtACornerIsValidForOcctAndReadsBack) {
  const Solid cube = make_box(Vec3(1, 1, 1));
  const Solid notch = make_box(Vec3(0.25, 0.5, 2), Placement{Vec3(0, 0.5, -0.5)});
  const Model block = boolean::combine(boolean::Operation::kDifference, cube, notch);
  ASSERT_EQ(block.solids.size(), 1u);
  const Solid slot = make_box(Vec3(0.5, 0.25, 1), Placement{Vec3(0.25, 0.25, 0.5)});
  const Model slotted = boolean::combine(boolean::Operation::kDifference, block.solids[0], slot);
  const double exact = 1.0 - 0.25 * 0.5 - 0.5 * 0.25 * 0.5;
  ASSERT_EQ(slotted.solids.size(), 1u);
  EXPECT_NEAR(volume(slotted), exact, 1e-12);
  // The case this is about: some loop of the result passes one point twice.
  bool pinched = false;
  for (const TrimmedPatch& p : slotted.solids[0].patches()) {
    for (int l = 0; l < p.region.size(); ++l) {
      std::vector<Vec3> corners;
      for (const TrimSegment& seg : p.region.loop(l).segments()) {
        const Vec3 x = p.surface.evaluate(seg.start().x(), seg.start().y());
        for (const Vec3& c : corners) pinched = pinched || (c - x).norm() < 1e-9;
        corners.push_back(x);
      }
    }
  }
  ASSERT_TRUE(pinched);
  const io::OracleCheck check = io::oracle_check(slotted);
  EXPECT_TRUE(check.valid);
  for (const std::string& problem : check.problems) ADD_FAILURE() << problem;
  EXPECT_EQ(check.free_edges, 0);
  ASSERT_EQ(check.solids.size(), 1u);
  EXPECT_NEAR(check.solids[0].volume, exact, 1e-9);
  const std::string path = testing::TempDir() + "slotted_block.brep";
  io::export_model(path, slotted);
  const Model back = io::import_model(path);
  ASSERT_EQ(back.solids.size(), 1u);
  EXPECT_TRUE(brep::check(back.solids[0], Tolerance{back.tolerance}).empty());
  EXPECT_NEAR(volume(back), exact, 1e-12);
  EXPECT_NEAR(mass_properties(back.solids[0]).area, mass_properties(slotted.solids[0]).area, 1e-12);
}

// Boxes sharing an edge: four faces meet along it, and their union is two solids, each a
// closed manifold shell (the faces of each box twinned around the edge, not across it).
TEST(BooleanOracle, BoxesSharingAnEdgeAreTwoSolidsValidForOcct) {
  const Solid a = make_box(Vec3(1, 1, 1)), b = make_box(Vec3(1, 1, 1), Placement{Vec3(1, 1, 0)});
  const Model both = boolean::combine(boolean::Operation::kUnion, a, b);
  ASSERT_EQ(both.solids.size(), 2u);
  for (const Solid& s : both.solids) {
    EXPECT_TRUE(brep::check(s).empty());
    EXPECT_EQ(s.patches().size(), 6u);
    EXPECT_NEAR(mass_properties(s).volume, 1.0, 1e-12);
  }
  const io::OracleCheck check = io::oracle_check(both);
  EXPECT_TRUE(check.valid);
  for (const std::string& problem : check.problems) ADD_FAILURE() << problem;
  EXPECT_EQ(check.free_edges, 0);
  EXPECT_EQ(check.solids.size(), 2u);
}

// OCCT's Boolean has no time limit of its own: the oracle's progress indicator breaks it once
// the limit has passed (the stress run gives it the engine's), and says so; without a limit it
// runs to the end.
TEST(BooleanOracle, OcctsBooleanStopsAtItsTimeLimit) {
  const Solid a = make_sphere(1.0), b = make_sphere(1.0, Placement{Vec3(0.5, 0.2, 0.1)});
  try {
    (void)io::oracle_boolean(io::OracleOperation::kUnion, a, b, 1e-7, 1e-9);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("OCCT's Boolean was still running after 1e-09 s"), std::string::npos)
        << e.what();
  }
  EXPECT_GT(volume(io::oracle_boolean(io::OracleOperation::kUnion, a, b, 1e-7, 0.0)), 4.0);
}

// Sample parts from occt-misc drilled by cylinders, against OCCT on the same solids.
TEST(BooleanOracle, DrilledSamplePartsAgreeWithOcct) {
  struct Drill {
    const char* file;
    Vec3 origin, axis, ref;
    double radius, length;
  };
  const std::vector<Drill> drills{
      {"step/screw.step", Vec3(-40, 0, -10), Vec3::UnitX(), Vec3::UnitY(), 3.0, 80.0},
      {"occ/Pump_Nut.brep", Vec3(82, 270, -50), Vec3::UnitZ(), Vec3::UnitX(), 4.0, 100.0},
  };
  for (const Drill& d : drills) {
    SCOPED_TRACE(d.file);
    const std::string path = test::kSampleData + d.file;
    const Model part = io::import_model(path);
    ASSERT_EQ(part.solids.size(), 1u);
    const Solid drill = make_cylinder(d.radius, d.length, Placement{d.origin, d.axis, d.ref});
    boolean::BooleanOptions options;
    options.tolerance = std::max(part.tolerance, 1e-7);
    const Model ours = boolean::combine(boolean::Operation::kDifference, part.solids[0], drill, options);
    const Model theirs = io::oracle_boolean(io::OracleOperation::kDifference, part.solids[0], drill, options.tolerance);
    const io::OracleCheck check = io::oracle_check(ours);
    EXPECT_TRUE(check.valid);
    EXPECT_EQ(check.free_edges, 0);
    const double v = volume(ours), w = volume(theirs);
    EXPECT_LT(v, volume(part) - 1.0);  // the drill took material away
    EXPECT_NEAR(v, w, 1e-6 * w);
  }
}

}  // namespace
}  // namespace brep
