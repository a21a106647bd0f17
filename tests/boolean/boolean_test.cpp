// Boolean operations against closed forms, with the result's validity.

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "boolean/arrangement.hpp"
#include "boolean/boolean.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "brep/text_format.hpp"
#include "base/error.hpp"
#include "brep/validity.hpp"
#include "geom/bounds.hpp"
#include "geom/line_segment.hpp"

namespace brep::boolean {
namespace {

using geom::Vec3;
const double kPi = std::numbers::pi;

double volume(const Model& m) {
  double v = 0.0;
  for (const Solid& s : m.solids) v += mass_properties(s).volume;
  return v;
}

void expect_valid(const Model& m) {
  for (const Solid& s : m.solids) {
    const std::vector<Defect> defects = check(s);
    for (const Defect& d : defects) ADD_FAILURE() << d.message;
  }
}

struct Expected {
  double union_volume, intersection_volume, difference_volume;
};

struct AllThree {
  Model u, i, d;
};

// Union, intersection and difference, each checked valid.
AllThree combine_valid(const Solid& a, const Solid& b) {
  AllThree r{combine(Operation::kUnion, a, b), combine(Operation::kIntersection, a, b),
             combine(Operation::kDifference, a, b)};
  expect_valid(r.u);
  expect_valid(r.i);
  expect_valid(r.d);
  return r;
}

void check_all(const Solid& a, const Solid& b, const Expected& want, double rel = 1e-9) {
  const auto [u, i, d] = combine_valid(a, b);
  EXPECT_NEAR(volume(u), want.union_volume, rel * want.union_volume) << "union";
  EXPECT_NEAR(volume(i), want.intersection_volume, rel * std::max(want.intersection_volume, 1.0)) << "intersection";
  EXPECT_NEAR(volume(d), want.difference_volume, rel * std::max(want.difference_volume, 1.0)) << "difference";
}

TEST(Boolean, OverlappingBoxes) {
  const Solid a = make_box(Vec3(2, 2, 2));
  const Solid b = make_box(Vec3(2, 2, 2), Placement{Vec3(1, 0.5, 0.25)});
  const double common = 1.0 * 1.5 * 1.75;
  check_all(a, b, {16.0 - common, common, 8.0 - common});
}

TEST(Boolean, SphereThroughABoxFace) {
  const Solid box = make_box(Vec3(2, 2, 2));
  Placement at;
  at.origin = Vec3(1, 1, 2);  // centred on the top face
  const Solid sphere = make_sphere(0.8, at);
  const double half = 2.0 / 3.0 * kPi * 0.8 * 0.8 * 0.8;
  check_all(box, sphere, {8.0 + half, half, 8.0 - half});
}

// A sphere centred in a cube pokes out through all six faces: six cut circles, two of them
// latitude circles that close on themselves in one lap (they used to be traced twice round,
// which made degenerate-looking edges and a wrong volume).
TEST(Boolean, SphereThroughEverySideOfABox) {
  const Solid box = make_box(Vec3(2, 2, 2));
  const Solid sphere = make_sphere(1.2, Placement{Vec3(1, 1, 1)});
  const double ball = 4.0 / 3.0 * kPi * 1.2 * 1.2 * 1.2;
  const double h = 0.2;  // each cap's height
  const double caps = 6.0 * kPi * h * h * (3.0 * 1.2 - h) / 3.0;
  const double common = ball - caps;
  // Six fitted cut circles, each within the fit tolerance (BooleanOptions::fit_tolerance):
  // at 1e-9 the difference was 1.6e-9 off its 1.6.
  check_all(box, sphere, {8.0 + caps, common, 8.0 - common});
}

TEST(Boolean, TwoSpheresMakeALens) {
  const Solid a = make_sphere(1.0);
  Placement at;
  at.origin = Vec3(1.2, 0.1, -0.05);
  const Solid b = make_sphere(0.9, at);
  // Lens of two spheres radii r1, r2 at distance d.
  const double r1 = 1.0, r2 = 0.9, d = at.origin.norm();
  const double lens = kPi * std::pow(r1 + r2 - d, 2) * (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
  const double va = 4.0 / 3.0 * kPi, vb = 4.0 / 3.0 * kPi * 0.729;
  check_all(a, b, {va + vb - lens, lens, va - lens});
}

TEST(Boolean, CylinderDrilledThroughABox) {
  const Solid box = make_box(Vec3(2, 2, 2));
  Placement at;
  at.origin = Vec3(1, 1, -1);
  const Solid drill = make_cylinder(0.5, 4.0, at);
  const double hole = kPi * 0.25 * 2.0;
  const double cyl = kPi * 0.25 * 4.0;
  check_all(box, drill, {8.0 + cyl - hole, hole, 8.0 - hole});
}


// A drilled box two million units from the origin, where coordinates keep about 5e-10: the SSI
// had chased fits and Newton steps to 3e-10 (4 s, and the result valid only at four times the
// tolerance). Its tolerances now stop at what the coordinates resolve.
TEST(Boolean, ADrilledBoxFarFromTheOriginKeepsItsTolerance) {
  const Vec3 far(2e6, 0, 0);
  const Solid box = make_box(Vec3(2, 2, 2), Placement{far});
  const Solid drill = make_cylinder(0.5, 4.0, Placement{far + Vec3(1, 1, -1)});
  const double hole = kPi * 0.25 * 2.0, cyl = kPi * 0.25 * 4.0;
  const std::array<std::pair<Operation, double>, 3> want{
      {{Operation::kUnion, 8.0 + cyl - hole}, {Operation::kIntersection, hole}, {Operation::kDifference, 8.0 - hole}}};
  for (const auto& [op, volume_wanted] : want) {
    BooleanStats stats;
    const Model m = combine(op, box, drill, {}, &stats);
    expect_valid(m);
    EXPECT_EQ(stats.tolerance, BooleanOptions{}.tolerance) << to_string(op);
    EXPECT_NEAR(volume(m), volume_wanted, 1e-9 * volume_wanted) << to_string(op);
  }
}

// Twice as far, 1e-7 is within 128 roundings of the coordinates: refused, naming the least
// tolerance that is not; at that tolerance the same Boolean is right.
TEST(Boolean, ATooFineToleranceForTheCoordinatesIsRefused) {
  const Vec3 far(4e6, 0, 0);
  const Solid box = make_box(Vec3(2, 2, 2), Placement{far});
  const Solid drill = make_cylinder(0.5, 4.0, Placement{far + Vec3(1, 1, -1)});
  try {
    combine(Operation::kDifference, box, drill);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coordinates reach 4e+06, where the tolerance 1e-07 is finer than their digits "
                                         "allow; raise it to at least 1.2e-07"),
              std::string::npos)
        << e.what();
  }
  BooleanOptions options;
  options.tolerance = 1.2e-7;
  const Model m = combine(Operation::kDifference, box, drill, options);
  expect_valid(m);
  EXPECT_NEAR(volume(m), 8.0 - kPi * 0.5, 1e-9 * 8.0);
}

// The box holds the quarter x, y >= 0 of the torus: its faces x = 0 and y = 0 cut the torus
// along meridians, one of them on the torus's seam.
TEST(Boolean, BoxTakesAQuarterOfATorus) {
  const Solid torus = make_torus(2.0, 0.5);
  const Solid box = make_box(Vec3(3, 3, 3), Placement{Vec3(0, 0, -1)});
  const double vt = 2 * kPi * kPi * 2.0 * 0.25, quarter = vt / 4;
  check_all(torus, box, {vt + 27.0 - quarter, quarter, vt - quarter});
}

TEST(Boolean, DisjointAndNestedSolids) {
  const Solid a = make_box(Vec3(1, 1, 1));
  check_all(a, make_box(Vec3(1, 1, 1), Placement{Vec3(3, 0, 0)}), {2.0, 0.0, 1.0});
  const Solid big = make_box(Vec3(3, 3, 3));
  const Solid ball = make_sphere(1.0, Placement{Vec3(1.5, 1.5, 1.5)});
  const double vs = 4.0 / 3.0 * kPi;
  check_all(big, ball, {27.0, vs, 27.0 - vs});
  // An empty result is an empty model, not an error.
  EXPECT_TRUE(combine(Operation::kIntersection, a, make_box(Vec3(1, 1, 1), Placement{Vec3(3, 0, 0)})).solids.empty());
  EXPECT_TRUE(combine(Operation::kDifference, ball, big).solids.empty());
}

// A ball taken out of the smaller of two boxes, touching its floor at the ball's pole: the void
// goes to the box that holds it, though the point it used to be placed by (its first trim's
// start, the pole) lies on that box's floor, and the larger box is a solid of one shell.
TEST(Boolean, AVoidTouchingItsBoxAtAPointStaysInThatBox) {
  Model boxes;
  boxes.solids = {make_box(Vec3(2, 2, 2)), make_box(Vec3(3, 3, 3), Placement{Vec3(5, 0, 0)})};
  Model ball;
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(0, 0, -1)}) {  // either pole on the floor
    ball.solids = {make_sphere(0.5, Placement{Vec3(1, 1, 0.5), axis, Vec3::UnitX()})};
    const Model m = combine(Operation::kDifference, boxes, ball);
    ASSERT_EQ(m.solids.size(), 2u);
    for (const Solid& s : m.solids) {
      geom::Box3 box;
      for (const TrimmedPatch& p : s.patches()) box.extend(geom::tight_box(p.surface));
      const bool small = box.max.x() < 3.0;
      EXPECT_EQ(s.patches().size(), small ? 7u : 6u) << "the box " << (small ? "holding the ball" : "beside it");
      EXPECT_NEAR(mass_properties(s).volume, small ? 8.0 - kPi / 6.0 : 27.0, 1e-9);
      EXPECT_TRUE(check(s).empty());
    }
  }
}

// Inclusion-exclusion and A - B = A - (A n B) on pairs without a closed form.
TEST(Boolean, VolumesAddUpOnFreeFormAndCurvedPairs) {
  struct Pair {
    const char* name;
    Solid a, b;
  };
  const std::vector<Pair> pairs{
      {"blob / sphere", make_blob(1.0, 0.2, 3), make_sphere(0.7, Placement{Vec3(0.6, 0.2, 0.1)})},
      {"cone / tilted cylinder", make_cone(1.0, 0.0, 2.0),
       make_cylinder(0.4, 3.0, Placement{Vec3(0.3, 0, -0.5), Vec3(1, 0, 0.2).normalized(), Vec3::UnitY()})},
      {"torus / sphere", make_torus(2.0, 0.6), make_sphere(1.0, Placement{Vec3(2, 0, 0.3)})},
  };
  for (const Pair& p : pairs) {
    SCOPED_TRACE(p.name);
    const double va = mass_properties(p.a).volume, vb = mass_properties(p.b).volume;
    const Model u = combine(Operation::kUnion, p.a, p.b);
    const Model i = combine(Operation::kIntersection, p.a, p.b);
    const Model d = combine(Operation::kDifference, p.a, p.b);
    expect_valid(u);
    expect_valid(i);
    expect_valid(d);
    EXPECT_GT(volume(i), 1e-3);
    EXPECT_NEAR(volume(u) + volume(i), va + vb, 1e-9 * (va + vb));
    EXPECT_NEAR(volume(d), va - volume(i), 1e-9 * va);
    // Union and intersection do not depend on the order, to the bit.
    EXPECT_EQ(volume(combine(Operation::kUnion, p.b, p.a)), volume(u));
    EXPECT_EQ(volume(combine(Operation::kIntersection, p.b, p.a)), volume(i));
  }
}

// Coincident faces: kept once where the solids share them (normals agree), dropped where they
// touch (normals opposed), A's kept by A - B where B's material ends.
TEST(Boolean, BoxesSharingAWholeFace) {
  check_all(make_box(Vec3(1, 1, 1)), make_box(Vec3(1, 1, 1), Placement{Vec3(1, 0, 0)}), {2.0, 0.0, 1.0});
}

TEST(Boolean, CoplanarOverlappingFaces) {
  // Both top faces in z = 1, overlapping in [1, 2]^2; the bottoms likewise in z = 0.
  check_all(make_box(Vec3(2, 2, 1)), make_box(Vec3(2, 2, 1), Placement{Vec3(1, 1, 0)}), {7.0, 1.0, 3.0});
}

// The union of boxes sharing a whole face is one box: the faces in one plane that meet along
// an edge are one face (the edge between them bounds nothing), six in all; kept apart on
// request. The same for boxes turned in space and against each other (B a quarter turn about
// the shared face's normal: the merged trims are carried through a rotation of the parameters).
TEST(Boolean, BoxesSharingAWholeFaceUniteIntoOneBoxOfSixFaces) {
  const Vec3 z = Vec3(1, 2, 2).normalized(), x = Vec3(2, -1, 0).normalized(), y = z.cross(x);
  struct Case {
    const char* name;
    Solid a, b;
  };
  const std::vector<Case> cases{
      {"axis-aligned", make_box(Vec3(1, 1, 1)), make_box(Vec3(1, 1, 1), Placement{Vec3(1, 0, 0)})},
      {"turned", make_box(Vec3(1, 1, 1), Placement{Vec3(0.5, 0.2, 0.1), z, x}),
       make_box(Vec3(1, 1, 1), Placement{Vec3(0.5, 0.2, 0.1) + 2.0 * x, z, y})},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Model one = combine(Operation::kUnion, c.a, c.b);
    expect_valid(one);
    ASSERT_EQ(one.solids.size(), 1u);
    EXPECT_EQ(one.solids[0].patches().size(), 6u);
    // The edges of the shared face's rim, each continued by its neighbour, are one edge each.
    EXPECT_EQ(one.solids[0].edges().size(), 12u);
    const MassProperties m = mass_properties(one.solids[0]);
    EXPECT_NEAR(m.volume, 2.0, 1e-12);
    EXPECT_NEAR(m.area, 10.0, 1e-12);
    BooleanOptions keep;
    keep.merge_coplanar_faces = false;
    const Model apart = combine(Operation::kUnion, c.a, c.b, keep);
    expect_valid(apart);
    ASSERT_EQ(apart.solids.size(), 1u);
    EXPECT_EQ(apart.solids[0].patches().size(), 10u);
    EXPECT_NEAR(mass_properties(apart.solids[0]).volume, 2.0, 1e-12);
  }
}

// A cube against a box twice as deep, sharing half of the deep box's side: an L-shaped prism
// of eight faces and eighteen edges (the front edges of both, in one line, are one edge each,
// and the side face's edge where the cube stood is gone).
// The union of two boxes as one valid solid of the given faces, edges, volume and area.
void expect_united_box_shape(const Solid& a, const Solid& b, std::size_t faces, std::size_t edges, double volume,
                             double area) {
  const Model u = combine(Operation::kUnion, a, b);
  expect_valid(u);
  ASSERT_EQ(u.solids.size(), 1u);
  EXPECT_EQ(u.solids[0].patches().size(), faces);
  EXPECT_EQ(u.solids[0].edges().size(), edges);
  const MassProperties m = mass_properties(u.solids[0]);
  EXPECT_NEAR(m.volume, volume, 1e-12);
  EXPECT_NEAR(m.area, area, 1e-12);
}

TEST(Boolean, BoxesOfTwoDepthsUniteIntoAnLShapedPrism) {
  expect_united_box_shape(make_box(Vec3(1, 1, 1)), make_box(Vec3(1, 2, 1), Placement{Vec3(1, 0, 0)}), 8, 18, 3.0, 14.0);
}

// Boxes overlapping in a corner with their tops and bottoms in one plane: each of those is one
// face of eight corners (with the eight sides, ten faces), and the union is valid with the area of
// the closed form.
TEST(Boolean, CoplanarOverlappingFacesUniteIntoOneFace) {
  expect_united_box_shape(make_box(Vec3(2, 2, 1)), make_box(Vec3(2, 2, 1), Placement{Vec3(1, 1, 0)}), 10, 24, 7.0,
                          2 * 7.0 + 12.0);
}

TEST(Boolean, IdenticalSolids) {
  const Solid box = make_box(Vec3(1, 2, 3));
  check_all(box, box, {6.0, 6.0, 0.0});
  const Solid ball = make_sphere(1.5);
  const double v = 4.0 / 3.0 * kPi * 1.5 * 1.5 * 1.5;
  check_all(ball, ball, {v, v, 0.0});
  EXPECT_TRUE(combine(Operation::kDifference, ball, ball).solids.empty());
}

TEST(Boolean, SpheresTouchingAtAPoint) {
  const double v = 4.0 / 3.0 * kPi;
  check_all(make_sphere(1.0), make_sphere(1.0, Placement{Vec3(2, 0, 0)}), {2 * v, 0.0, v});
}

// A cylinder along the sphere's pole axis: both poles inside it (the napkin ring).
TEST(Boolean, CylinderThroughTheSpherePoles) {
  const double r = 0.3, vs = 4.0 / 3.0 * kPi, vc = kPi * r * r * 4.0;
  const double ring = vs * std::pow(1.0 - r * r, 1.5), inside = vs - ring;
  check_all(make_sphere(1.0), make_cylinder(r, 4.0, Placement{Vec3(0, 0, -2)}), {vs + vc - inside, inside, ring});
}

// Equal perpendicular cylinders: the intersection curves cross at two singular points.
TEST(Boolean, EqualPerpendicularCylindersMakeABicylinder) {
  const Solid a = make_cylinder(1.0, 4.0, Placement{Vec3(0, 0, -2)});
  const Solid b = make_cylinder(1.0, 4.0, Placement{Vec3(-2, 0, 0), Vec3::UnitX(), Vec3::UnitY()});
  const double vc = 4.0 * kPi, bi = 16.0 / 3.0;
  check_all(a, b, {2 * vc - bi, bi, vc - bi});
}

// A box face in the plane of the sphere's seam (and through both poles), and one through the
// poles off the seam: each takes a hemisphere.
TEST(Boolean, BoxFacesOnTheSeamAndThroughThePoles) {
  const Solid ball = make_sphere(1.0);
  const double vs = 4.0 / 3.0 * kPi, half = vs / 2;
  check_all(ball, make_box(Vec3(4, 2, 4), Placement{Vec3(-2, 0, -2)}), {vs + 32.0 - half, half, half});
  check_all(ball, make_box(Vec3(2, 4, 4), Placement{Vec3(0, -2, -2)}), {vs + 32.0 - half, half, half});
  // A cap off the poles: height 0.7. The cut circle is fitted to 1e-10 of the model's size
  // (the box's diagonal, 6); at 1e-9 the cap's volume was 1.5e-9 off.
  const double cap = kPi * 0.49 * (3.0 - 0.7) / 3.0;
  check_all(ball, make_box(Vec3(2, 4, 4), Placement{Vec3(0.3, -2, -2)}), {vs + 32.0 - cap, cap, vs - cap});
}

// Near-coincident faces: B stands on A's top face, its bottom `offset` into A (or above it,
// when negative). At ten tolerances the overlap is a slab of its own; at a tenth of one the
// faces are one and the slab is within the tolerance of nothing (area x tolerance).
void check_stacked(double offset, double slack) {
  const Solid a = make_box(Vec3(1, 1, 1));
  const Solid b = make_box(Vec3(0.5, 0.75, 1), Placement{Vec3(0.25, 0.125, 1.0 - offset)});
  const double slab = std::max(offset, 0.0) * 0.5 * 0.75, vb = 0.375;
  const auto [u, i, d] = combine_valid(a, b);
  EXPECT_NEAR(volume(u), 1.0 + vb - slab, slack) << "union, offset " << offset;
  EXPECT_NEAR(volume(i), slab, slack) << "intersection, offset " << offset;
  EXPECT_NEAR(volume(d), 1.0 - slab, slack) << "difference, offset " << offset;
  // Apart by more than the tolerance the union is two solids; touching or overlapping, one.
  EXPECT_EQ(u.solids.size(), offset < -1e-7 ? 2u : 1u) << "offset " << offset;
}

TEST(Boolean, NearCoincidentFacesTenTolerancesApart) {
  check_stacked(1e-6, 1e-12);
  check_stacked(-1e-6, 1e-12);
}

TEST(Boolean, NearCoincidentFacesATenthOfTheToleranceApart) {
  const double area_times_tolerance = 0.375 * 1e-7;
  check_stacked(1e-8, area_times_tolerance);
  check_stacked(-1e-8, area_times_tolerance);
}

// Concentric spheres a tenth of the tolerance apart, their nets turned apart (their poles and
// seams elsewhere): one surface to the Boolean, though no control point agrees. SSI had marched
// along the coincidence until the time ran out. The union is the larger ball, the intersection
// the smaller, either difference empty, all within the area times the tolerance.
TEST(Boolean, ConcentricSpheresATenthOfTheToleranceApart) {
  const double r = 1.1, gap = 1e-8, tol = 1e-7;
  const Solid a = make_sphere(r, Placement{Vec3(0.2, -0.1, 0.3), Vec3(0.6, 0.0, 0.8), Vec3(0.0, 1.0, 0.0)});
  const Solid b = make_sphere(r + gap, Placement{Vec3(0.2, -0.1, 0.3)});
  const double band = 4.0 * kPi * r * r * tol;
  const auto [u, i, d] = combine_valid(a, b);
  EXPECT_NEAR(volume(u), 4.0 / 3.0 * kPi * std::pow(r + gap, 3), band);
  EXPECT_NEAR(volume(i), 4.0 / 3.0 * kPi * std::pow(r, 3), band);
  EXPECT_NEAR(volume(d), 0.0, band);
  EXPECT_NEAR(volume(combine(Operation::kDifference, b, a)), 0.0, band);
}

// Coaxial cylinders, a short one over the middle of a long one, their radii 10x and 0.1x the
// tolerance apart. Ten: the walls are two faces that never meet (SSI had subdivided both to the
// tolerance, 18 s, and the union's cap ring, ten tolerances wide, took its face point from the
// hole inside it). A tenth: the short wall lies on the long one (its caps' circles a hair
// wider than the long wall, once grazing the edges of the cap's square). Volumes within the
// tolerance band of the closed forms; A - B is the long cylinder's two ends either way.
// With the seams a turn apart too (0.3 and 1 rad): the union's cap ring, ten tolerances wide
// between the cap's rim and the cut of the narrow wall, held no offset from the cut that kept
// twice the tolerance from it and half the offset from the rim, and no face point was found;
// the point midway to the rim is.
TEST(Boolean, CoaxialCylindersTenAndATenthOfTheToleranceApart) {
  const double r = 0.6, tol = 1e-7;
  const Placement axis{Vec3(0.1, 0.2, 0.3), Vec3(0.6, 0.0, 0.8), Vec3(0.0, 1.0, 0.0)};
  const Solid a = make_cylinder(r, 2.0, axis);
  for (const auto& [gap, seam] : {std::pair{10 * tol, 0.0}, {10 * tol, 0.3}, {10 * tol, 1.0}, {0.1 * tol, 0.0}}) {
    SCOPED_TRACE(fmt::format("radii {} apart, seams {} rad apart", gap, seam));
    const Vec3 ref = std::cos(seam) * axis.ref_direction + std::sin(seam) * Vec3(0.8, 0.0, -0.6);
    const Solid b = make_cylinder(r + gap, 1.0, Placement{axis.origin + 0.5 * axis.axis, axis.axis, ref});
    const double shell = kPi * ((r + gap) * (r + gap) - r * r);
    const double band = 2 * kPi * r * 3.0 * tol;
    const auto [u, i, d] = combine_valid(a, b);
    EXPECT_NEAR(volume(u), 2 * kPi * r * r + shell, band);
    EXPECT_NEAR(volume(i), kPi * r * r, band);
    EXPECT_NEAR(volume(d), kPi * r * r, band);
    EXPECT_NEAR(volume(combine(Operation::kDifference, b, a)), shell, band);
  }
}

// Coaxial cylinders whose radii are one tolerance apart, seams aligned or not: the narrow
// wall's cut on the wide cap runs along the cap's rim about the tolerance from it, neither on
// it nor off it, and the curve intersection split the two until its bound (a clear error, but
// at a tolerance the operation could have grown to). Such a run is neither one edge nor two:
// the operation runs at twice the tolerance, where the walls are one.
TEST(Boolean, CoaxialCylindersOneToleranceApartAreOneAtTwiceIt) {
  const double r = 0.5, tol = 1e-7;
  const Solid wide = make_cylinder(r + tol, 1.0);
  for (const double seam : {0.0, 0.3}) {
    SCOPED_TRACE(fmt::format("seams {} rad apart", seam));
    const Solid tall = make_cylinder(r, 2.0, Placement{Vec3(0, 0, -0.5), Vec3::UnitZ(), Vec3(std::cos(seam), std::sin(seam), 0)});
    BooleanStats stats;
    const Model u = combine(Operation::kUnion, wide, tall, {}, &stats);
    expect_valid(u);
    EXPECT_EQ(u.tolerance, 2 * tol);
    EXPECT_NEAR(volume(u), 2 * kPi * r * r, 2 * kPi * r * 3.0 * 2 * tol);
    const Model i = combine(Operation::kIntersection, wide, tall);
    expect_valid(i);
    EXPECT_NEAR(volume(i), kPi * r * r, 2 * kPi * r * 3.0 * 2 * tol);
  }
}

// Concentric spheres exactly one tolerance apart are neither one surface nor two at that
// tolerance (SSI had marched along them until the time ran out): the operation runs at twice
// it, where they are one.
TEST(Boolean, ConcentricSpheresOneToleranceApartAreOneAtTwiceIt) {
  const double r = 0.9, tol = 1e-7;
  const Solid a = make_sphere(r, Placement{Vec3(0.2, -0.1, 0.3), Vec3(0.6, 0.0, 0.8), Vec3(0.0, 1.0, 0.0)});
  const Solid b = make_sphere(r + tol, Placement{Vec3(0.2, -0.1, 0.3)});
  BooleanStats stats;
  const Model u = combine(Operation::kUnion, a, b, {}, &stats);
  expect_valid(u);
  EXPECT_EQ(u.tolerance, 2 * tol);
  EXPECT_EQ(stats.tolerance, 2 * tol);
  EXPECT_NEAR(volume(u), 4.0 / 3.0 * kPi * std::pow(r + tol, 3), 4 * kPi * r * r * 2 * tol);
  BooleanOptions strict;
  strict.max_tolerance_growth = 1.0;
  try {
    combine(Operation::kUnion, a, b, strict);
    ADD_FAILURE() << "no error without tolerance growth";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("neither one face nor two"), std::string::npos) << e.what();
  }
}

// Faces ten tolerances apart merge when asked (the operation's tolerance raised to the fuzzy
// value): the union of boxes a hair apart is one solid.
TEST(Boolean, AFuzzyToleranceMergesNearCoincidentFaces) {
  const Solid a = make_box(Vec3(1, 1, 1));
  const Solid b = make_box(Vec3(0.5, 0.75, 1), Placement{Vec3(0.25, 0.125, 1.0 + 1e-6)});
  EXPECT_EQ(combine(Operation::kUnion, a, b).solids.size(), 2u);
  BooleanOptions fuzzy;
  fuzzy.tolerance = 1e-5;
  const Model u = combine(Operation::kUnion, a, b, fuzzy);
  ASSERT_EQ(u.solids.size(), 1u);
  EXPECT_TRUE(check(u.solids.front(), Tolerance{1e-5}).empty());
  EXPECT_NEAR(volume(u), 1.375, 0.375 * 1e-5);
  EXPECT_TRUE(combine(Operation::kIntersection, a, b, fuzzy).solids.empty());
  EXPECT_NEAR(volume(combine(Operation::kDifference, a, b, fuzzy)), 1.0, 1e-12);
}

// Coaxial cylinders of one radius, one standing on the other's middle: the walls coincide
// between z = 1 and 2, and each cap's circle lies on the other's wall. The circle is inscribed
// in the cap's square, touching its edges: SSI's march went on through those touches (it had
// stopped there, a square root of the tolerance short, and the cut fell apart), and ended on
// the wall's seam, not on the touch beside it (ref 0 puts the two at one point).
TEST(Boolean, CoaxialCylindersOfOneRadius) {
  const Solid a = make_cylinder(1.0, 2.0);
  for (const double angle : {0.0, 0.3, 1.0}) {
    SCOPED_TRACE(fmt::format("B's seam at {} rad", angle));
    const Solid b = make_cylinder(1.0, 2.0, Placement{Vec3(0, 0, 1), Vec3::UnitZ(), Vec3(std::cos(angle), std::sin(angle), 0)});
    check_all(a, b, {3 * kPi, kPi, kPi});
  }
}

// Their walls one surface over a hundredth of their height, and a thousandth: neither wall lies
// wholly on the other, and the overlap is narrower than the rows of samples that find offset
// pairs and the pieces that find coincident regions (the search traced tangent curves through
// it: "no point found inside a face"). Stacked end to end they touch along a circle.
TEST(Boolean, CoaxialCylindersOfOneRadiusOverlappingByAHundredthOfTheirHeight) {
  const Solid a = make_cylinder(1.0, 2.0);
  for (const double overlap : {0.02, 0.002}) {
    for (const double angle : {0.0, 0.6}) {
      SCOPED_TRACE(fmt::format("overlap {}, B's seam at {} rad", overlap, angle));
      const Solid b = make_cylinder(1.0, 2.0,
                                    Placement{Vec3(0, 0, 2 - overlap), Vec3::UnitZ(), Vec3(std::cos(angle), std::sin(angle), 0)});
      check_all(a, b, {kPi * (4 - overlap), kPi * overlap, kPi * (2 - overlap)});
    }
  }
  const Solid stacked = make_cylinder(1.0, 2.0, Placement{Vec3(0, 0, 2), Vec3::UnitZ(), Vec3(0.6, 0.8, 0)});
  check_all(a, stacked, {4 * kPi, 0.0, 2 * kPi});
}

// Tangent contact along lines: a cylinder inside a box touching two of its faces.
TEST(Boolean, CylinderTouchingBoxFacesAlongLines) {
  const Solid box = make_box(Vec3(2, 1, 1));
  const Solid cyl = make_cylinder(0.5, 0.6, Placement{Vec3(1, 0.5, 0.2)});
  const double vc = kPi * 0.25 * 0.6;
  check_all(box, cyl, {2.0, vc, 2.0 - vc});
}

// Three orthogonal cylinders, the third cutting the bicylinder: 8 (2 - sqrt 2) r^3.
TEST(Boolean, TricylinderFromARepeatedBoolean) {
  const Model bi = combine(Operation::kIntersection, make_cylinder(1.0, 4.0, Placement{Vec3(0, 0, -2)}),
                           make_cylinder(1.0, 4.0, Placement{Vec3(-2, 0, 0), Vec3::UnitX(), Vec3::UnitY()}));
  ASSERT_EQ(bi.solids.size(), 1u);
  const Solid third = make_cylinder(1.0, 4.0, Placement{Vec3(0, -2, 0), Vec3::UnitY(), Vec3::UnitZ()});
  const double tri = 8.0 * (2.0 - std::sqrt(2.0));
  const Model m = combine(Operation::kIntersection, bi.solids[0], third);
  expect_valid(m);
  // Two fits in a row, each within 1e-10 of the model's size: measured 2.9e-10.
  EXPECT_NEAR(volume(m), tri, 1e-9 * tri);
  const Model d = combine(Operation::kDifference, bi.solids[0], third);
  expect_valid(d);
  EXPECT_NEAR(volume(d), 16.0 / 3.0 - tri, 1e-9 * tri);
  const Model u = combine(Operation::kUnion, bi.solids[0], third);
  expect_valid(u);
  EXPECT_NEAR(volume(u), 16.0 / 3.0 + 4.0 * std::numbers::pi - tri, 1e-9 * tri);
  // Fitted ten times looser, the intersection is about ten times farther (2.9e-9): the fit is
  // what bounds the error.
  BooleanOptions loose;
  loose.fit_tolerance = 1e-9;
  const Model far = combine(Operation::kIntersection, combine(Operation::kIntersection,
      make_cylinder(1.0, 4.0, Placement{Vec3(0, 0, -2)}),
      make_cylinder(1.0, 4.0, Placement{Vec3(-2, 0, 0), Vec3::UnitX(), Vec3::UnitY()}), loose).solids.at(0), third, loose);
  expect_valid(far);
  EXPECT_NEAR(volume(far), tri, 4e-9 * tri);
  EXPECT_GT(std::abs(volume(far) - tri), std::abs(volume(m) - tri));
  loose.fit_tolerance = 0.0;
  EXPECT_THROW(combine(Operation::kIntersection, bi.solids[0], third, loose), Error);
}

TEST(Boolean, SameBitsOnOneThreadAndOnAll) {
  const Solid a = make_blob(1.0, 0.2, 5);
  const Solid b = make_torus(0.8, 0.3, Placement{Vec3(0.3, 0.1, 0.2), Vec3(0.2, 1, 0.3).normalized(), Vec3::UnitX()});
  BooleanOptions one, all;
  one.threads = 1;
  all.threads = 0;
  const auto bits = [](const Model& m) {
    std::ostringstream out;
    write_text(out, m);
    return out.str();
  };
  for (Operation op : {Operation::kUnion, Operation::kIntersection, Operation::kDifference}) {
    const std::string first = bits(combine(op, a, b, one));
    EXPECT_EQ(first, bits(combine(op, a, b, all))) << to_string(op) << ": one thread and all";
    EXPECT_EQ(first, bits(combine(op, a, b, one))) << to_string(op) << ": a rerun";
  }
}

TEST(Boolean, AModelStandsForTheUnionOfItsSolids) {
  Model two;
  two.solids.push_back(make_box(Vec3(1, 1, 1)));
  two.solids.push_back(make_box(Vec3(1, 1, 1), Placement{Vec3(0.5, 0, 0)}));  // overlapping the first by half
  Model bar;
  bar.solids.push_back(make_box(Vec3(3, 0.5, 0.5), Placement{Vec3(-1, 0.25, 0.25)}));
  EXPECT_NEAR(volume(combine(Operation::kDifference, two, bar)), 1.5 - 1.5 * 0.25, 1e-12);
  EXPECT_NEAR(volume(combine(Operation::kIntersection, two, bar)), 1.5 * 0.25, 1e-12);
  EXPECT_THROW(combine(Operation::kUnion, Model{}, bar), Error);
}

TEST(Boolean, OpenInputIsAnErrorNamingItsOpenEdges) {
  const Solid box = make_box(Vec3(1, 1, 1));
  std::vector<TrimmedPatch> five(box.patches().begin(), box.patches().end() - 1);
  const Solid open = link_by_geometry(std::move(five), 1e-7);
  try {
    combine(Operation::kUnion, open, make_sphere(0.5));
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("solid A is not closed: 4 open edge(s): edge"), std::string::npos) << e.what();
  }
}

// A time limit ends the operation with an error that says so; without one the same
// operation completes.
TEST(Boolean, ATimeLimitEndsTheOperationWithAnError) {
  const Solid a = make_blob(1.0, 0.2, 3), b = make_blob(1.0, 0.2, 4, Placement{Vec3(0.5, 0.2, 0.1)});
  BooleanOptions options;
  options.time_limit = 1e-9;
  try {
    (void)combine(Operation::kUnion, a, b, options);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the time budget of 1e-09 s ran out"), std::string::npos) << e.what();
  }
  options.time_limit = 0.0;
  EXPECT_GT(volume(combine(Operation::kUnion, a, b, options)), 4.0);
}

// The heap grows by far more than a kilobyte while two blobs are intersected (SSI's patches
// and marched points alone), so a 1 KiB budget ends the union with an error saying so; a
// generous one changes nothing.
TEST(Boolean, AMemoryLimitEndsTheOperationWithAnError) {
  const Solid a = make_blob(1.0, 0.2, 3), b = make_blob(1.0, 0.2, 4, Placement{Vec3(0.5, 0.2, 0.1)});
  BooleanOptions options;
  options.threads = 1;
  options.memory_limit = 1024;
  try {
    (void)combine(Operation::kUnion, a, b, options);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the memory budget of 1024 bytes ran out"), std::string::npos) << e.what();
  }
  options.memory_limit = std::size_t{1} << 34;
  const double limited = volume(combine(Operation::kUnion, a, b, options));
  options.memory_limit = 0;
  EXPECT_EQ(limited, volume(combine(Operation::kUnion, a, b, options)));
}

// A cut that ends inside another one (a T: an edge of the other solid ends there on a face of
// this one, where that solid is not manifold) splits it there. Left whole, the ending cut
// dangled and was pruned, and its face was lost (seed 4's case 109, ten Booleans of boxes: a
// face of the union went missing).
TEST(Arrangement, ACutEndingInsideAnotherSplitsItThere) {
  const Solid box = make_box(Vec3(1, 1, 1));
  const TrimmedPatch& face = box.patch(0);
  const double u0 = face.surface.first_u(), u1 = face.surface.last_u(), v0 = face.surface.first_v(),
               v1 = face.surface.last_v();
  const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
  const std::vector<geom::NurbsCurve2> cuts{geom::line_segment<2>(geom::Vec2(u0, vm), geom::Vec2(u1, vm)),
                                            geom::line_segment<2>(geom::Vec2(um, vm), geom::Vec2(um, v1))};
  const double ptol = 1e-9;
  const std::vector<Cycle> cycles = arrange(face, cuts, {}, ptol, 1e-9);
  std::vector<double> areas;
  for (const Cycle& c : cycles) areas.push_back(c.loop.signed_area() / ((u1 - u0) * (v1 - v0)));
  std::sort(areas.begin(), areas.end());
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_NEAR(areas[0], 0.25, 1e-12);
  EXPECT_NEAR(areas[1], 0.25, 1e-12);
  EXPECT_NEAR(areas[2], 0.5, 1e-12);
  // The long cut is two pieces, each with a face on either side.
  for (const Cycle& c : cycles) {
    for (std::size_t j = 0; j < c.cut.size(); ++j) {
      if (c.cut[j] == 0) {
        EXPECT_TRUE(c.piece[j] == 0 || c.piece[j] == 1);
      } else if (c.cut[j] == 1) {
        EXPECT_EQ(c.piece[j], 0);
      }
    }
  }
}

// Two cuts that overlap on a stretch (two faces of the other solid meeting along an edge that
// lies in this face: each meets the face along that edge and further on) and a third ending on
// the overlap (`brep stress` seed 6 case 10, ten Booleans of boxes). Split at each other's
// ends, the two shared the stretch; the walk round it left a curve unclosed ("no point found
// inside a face": a face of one segment). The stretch is one edge: three faces, as for a T.
TEST(Arrangement, CutsOverlappingOnAStretchAreOneCurveThere) {
  const Solid box = make_box(Vec3(1, 1, 1));
  const TrimmedPatch& face = box.patch(0);
  const double u0 = face.surface.first_u(), u1 = face.surface.last_u(), v0 = face.surface.first_v(),
               v1 = face.surface.last_v();
  const auto at = [&](double s, double t) { return geom::Vec2(u0 + s * (u1 - u0), v0 + t * (v1 - v0)); };
  const std::vector<geom::NurbsCurve2> cuts{geom::line_segment<2>(at(0.5, 1.0), at(0.5, 0.6)),
                                            geom::line_segment<2>(at(0.5, 0.6), at(0.0, 0.6)),
                                            geom::line_segment<2>(at(0.25, 0.6), at(1.0, 0.6))};
  const double ptol = 1e-9;
  const std::vector<Cycle> cycles = arrange(face, cuts, {}, ptol, 1e-9);
  std::vector<double> areas;
  for (const Cycle& c : cycles) {
    EXPECT_LE((c.loop.segments().back().end() - c.loop.segments().front().start()).norm(), ptol) << "not closed";
    areas.push_back(c.loop.signed_area() / ((u1 - u0) * (v1 - v0)));
  }
  std::sort(areas.begin(), areas.end());
  ASSERT_EQ(areas.size(), 3u);
  EXPECT_NEAR(areas[0], 0.2, 1e-12);
  EXPECT_NEAR(areas[1], 0.2, 1e-12);
  EXPECT_NEAR(areas[2], 0.6, 1e-12);
}

}  // namespace
}  // namespace brep::boolean
