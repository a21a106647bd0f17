// The Boolean on every pair of the primitives (box, sphere, cylinder, cone, torus, free-form
// blob), each pair in a general placement (the second turned off every axis and moved off
// centre) and in a special one (faces on faces, coaxial, poles and seams inside, a torus on
// a cap edge, the bicylinder), all three operations. Every result is checked the same way:
// valid by the engine's check; written to STEP and read back by OCCT, valid for BRepCheck with
// no free edges and the same volume; the volume against the closed form where the placement
// has one (coaxial solids of revolution by exact cross-sections), else against OCCT's Boolean
// of OCCT's own analytic primitives; inclusion-exclusion; union and intersection the same
// with the arguments swapped; the same bits on one thread and on all.
// `oracle_test --gtest_filter='*BooleanMatrix*'` runs them (42 pairs).

#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "boolean/boolean.hpp"
#include "brep/mass_properties.hpp"
#include "brep/text_format.hpp"
#include "brep/validity.hpp"
#include "io_step/export.hpp"
#include "io_step/oracle.hpp"
#include "stress/closed_forms.hpp"
#include "stress/shape_spec.hpp"
#include "tests/oracle/occt_primitives.hpp"
#include "tests/support/coaxial_volumes.hpp"

namespace brep {
namespace {

using boolean::Operation;
using geom::Vec3;
using stress::ShapeKind;
using stress::ShapeSpec;
using test::CoaxialOperation;
using test::CrossSection;

constexpr double kPi = 3.14159265358979323846;
constexpr Operation kOperations[3] = {Operation::kUnion, Operation::kIntersection, Operation::kDifference};

// Agreement asked of the engine's volume, as fractions of the operands' volumes: with a closed
// form 1e-9; with OCCT's Boolean 1e-6 (of its analytic primitives, and of the NURBS blob:
// OCCT's own errors here stay below 2e-8).
constexpr double kClosedFormAgreement = 1e-9;
constexpr double kOcctAgreement = 1e-6;
// Inclusion-exclusion and the swapped arguments: the engine against itself.
constexpr double kSelfAgreement = 1e-9;
// The STEP file as OCCT reads it back, by OCCT's volume integration.
constexpr double kStepAgreement = 1e-6;

ShapeSpec shape(ShapeKind kind, Vec3 size, Placement at = {}) {
  ShapeSpec s;
  s.kind = kind;
  s.size = size;
  s.at = at;
  s.blob_seed = 3;
  return s;
}

ShapeSpec box(Placement at = {}) { return shape(ShapeKind::kBox, Vec3(2, 2, 2), at); }
ShapeSpec sphere(Placement at = {}) { return shape(ShapeKind::kSphere, Vec3(1, 0, 0), at); }
ShapeSpec cylinder(double r, double h, Placement at = {}) { return shape(ShapeKind::kCylinder, Vec3(r, h, 0), at); }
ShapeSpec cone(Placement at = {}) { return shape(ShapeKind::kCone, Vec3(0.8, 0.3, 1.6), at); }
ShapeSpec torus(double major, double minor, Placement at = {}) {
  return shape(ShapeKind::kTorus, Vec3(major, minor, 0), at);
}
ShapeSpec blob(Placement at = {}) { return shape(ShapeKind::kBlob, Vec3(1, 0.15, 0), at); }

Placement at(Vec3 origin, Vec3 axis = Vec3::UnitZ(), Vec3 ref = Vec3::UnitX()) { return {origin, axis, ref}; }

struct MatrixCase {
  std::string name;
  ShapeSpec a, b;
  // Union, intersection, difference by closed form, where there is one; computed when the
  // test runs, not when it is registered (every run of the test binary registers all).
  std::function<std::array<double, 3>()> exact;
};

// Volumes of a op b for A and B of volumes va, vb with common part c.
std::array<double, 3> from_common(double va, double vb, double c) { return {va + vb - c, c, va - c}; }

std::array<double, 3> coaxial(const CrossSection& a, const CrossSection& b, double z0, double z1,
                              std::vector<double> breaks) {
  return {test::coaxial_volume(CoaxialOperation::kUnion, a, b, z0, z1, breaks),
          test::coaxial_volume(CoaxialOperation::kIntersection, a, b, z0, z1, breaks),
          test::coaxial_volume(CoaxialOperation::kDifference, a, b, z0, z1, breaks)};
}

double vol(const ShapeSpec& s) { return *stress::closed_volume(s); }

// Faces on faces, coaxial and concentric solids, poles inside, tangent tubes; the blob's
// pairs have no closed form.
std::vector<MatrixCase> special_cases() {
  const double cyl = vol(cylinder(0.5, 2)), cn = vol(cone()), box_v = 8.0;
  const double half_torus = 0.5 * vol(torus(0.6, 0.3));
  const CrossSection unit_ball = test::sphere_section(1.0);
  const CrossSection cone_up = test::cone_section(0.8, 0.3, 0.0, 1.6);
  return {
      {"box / box with faces on faces", box(), box(at(Vec3(1, 0.5, 0))), [=] { return from_common(8, 8, 3); }},
      {"box / box sharing a whole face", box(), box(at(Vec3(2, 0, 0))), [=] { return from_common(8, 8, 0); }},
      {"sphere / sphere identical", sphere(), sphere(), [=] { return from_common(4 * kPi / 3, 4 * kPi / 3, 4 * kPi / 3); }},
      {"box / sphere centred on a face", box(), sphere(at(Vec3(1, 1, 2))),
       [=] { return from_common(box_v, 4 * kPi / 3, 2 * kPi / 3); }},
      {"box / cylinder with caps on faces", box(), cylinder(0.5, 2, at(Vec3(1, 1, 0))), [=] { return from_common(box_v, cyl, cyl); }},
      {"box / cone on a face", box(), cone(at(Vec3(1, 1, 0))), [=] { return from_common(box_v, cn, cn); }},
      {"box / torus centred on a face", box(), torus(0.6, 0.3, at(Vec3(1, 1, 2))),
       [=] { return from_common(box_v, 2 * half_torus, half_torus); }},
      {"box / blob centred on a face", box(), blob(at(Vec3(1, 1, 2))), nullptr},
      {"sphere / sphere with poles inside", sphere(), sphere(at(Vec3(0, 0, 1))),
       [=] { return from_common(4 * kPi / 3, 4 * kPi / 3, stress::ball_lens_volume(1, 1, 1)); }},
      {"sphere / cylinder along the pole axis", sphere(), cylinder(0.5, 3, at(Vec3(0, 0, -1.5))),
       [=] { return coaxial(unit_ball, test::cylinder_section(0.5, -1.5, 1.5), -1.5, 1.5, {-1, 1}); }},
      {"sphere / cone on the axis", sphere(), cone(at(Vec3(0, 0, -0.8))),
       [=] { return coaxial(unit_ball, test::cone_section(0.8, 0.3, -0.8, 0.8), -1, 1, {-0.8, 0.8}); }},
      {"sphere / torus concentric", sphere(), torus(0.8, 0.3),
       [=] { return coaxial(unit_ball, test::torus_section(0.8, 0.3), -1, 1, {-0.3, 0.3}); }},
      {"sphere / blob, the sphere inside", blob(), shape(ShapeKind::kSphere, Vec3(0.5, 0, 0), at(Vec3(0.2, 0.1, 0))),
       nullptr},
      {"cylinder / cylinder: the bicylinder", cylinder(0.5, 2, at(Vec3(0, 0, -1))),
       cylinder(0.5, 2, at(Vec3(-1, 0, 0), Vec3::UnitX(), Vec3::UnitY())), [=] { return from_common(cyl, cyl, 16 * 0.125 / 3); }},
      {"cylinder / cone on the cap", cylinder(0.5, 2), cone(at(Vec3(0, 0, 2))),
       [=] { return coaxial(test::cylinder_section(0.5, 0, 2), test::cone_section(0.8, 0.3, 2, 3.6), 0, 3.6, {2}); }},
      {"cylinder / torus whose equator is the cap's edge", cylinder(0.5, 2), torus(0.5, 0.2, at(Vec3(0, 0, 2))),
       [=] { return coaxial(test::cylinder_section(0.5, 0, 2), test::torus_section(0.5, 0.2, 2), 0, 2.2, {1.8, 2}); }},
      {"cylinder / blob along the pole axis", blob(), cylinder(0.3, 3, at(Vec3(0, 0, -1.5))), nullptr},
      {"cone / cone opposed", cone(), cone(at(Vec3(0, 0, 1.6), -Vec3::UnitZ())),
       [=] { return coaxial(cone_up, test::cone_section(0.8, 0.3, 1.6, 0.0), 0, 1.6, {}); }},
      {"cone / torus on the cone's side", cone(), torus(0.55, 0.2, at(Vec3(0, 0, 0.8))),
       [=] { return coaxial(cone_up, test::torus_section(0.55, 0.2, 0.8), 0, 1.6, {0.6, 1.0}); }},
      {"cone / blob on the axis", blob(), cone(at(Vec3(0, 0, -0.8))), nullptr},
      {"torus / torus on one axis", torus(0.8, 0.3), torus(0.8, 0.3, at(Vec3(0, 0, 0.3))),
       [=] { return coaxial(test::torus_section(0.8, 0.3), test::torus_section(0.8, 0.3, 0.3), -0.3, 0.6, {0, 0.3}); }},
      {"torus / blob around the equator", blob(), torus(1.0, 0.3), nullptr},
      {"blob / blob of another seed", blob(), [] {
         ShapeSpec other = blob(at(Vec3(0.3, 0, 0.1)));
         other.blob_seed = 5;
         return other;
       }(), nullptr},
  };
}

// The second solid turned off every axis, its middle moved off the first's.
std::vector<MatrixCase> general_cases() {
  const std::vector<ShapeSpec> shapes{box(), sphere(), cylinder(0.5, 2), cone(), torus(0.8, 0.3), blob()};
  const Vec3 axis = Vec3(0.36, -0.48, 0.8), ref = Vec3(0.8, 0.6, 0);
  const Vec3 offset(0.23, -0.17, 0.29);
  std::vector<MatrixCase> out;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t j = i; j < shapes.size(); ++j) {
      ShapeSpec b = shapes[j];
      const Vec3 c = stress::local_centre(b);
      const Vec3 centre = stress::local_centre(shapes[i]) + offset;
      b.at = at(centre - (c.x() * ref + c.y() * axis.cross(ref) + c.z() * axis), axis, ref);
      if (b.kind == ShapeKind::kBlob) b.blob_seed = 5;
      out.push_back({fmt::format("{} / {} in general position", stress::to_string(shapes[i].kind),
                                 stress::to_string(b.kind)),
                     shapes[i], b, nullptr});
    }
  }
  return out;
}

double volume(const Model& m) {
  double v = 0.0;
  for (const Solid& s : m.solids) v += mass_properties(s).volume;
  return v;
}

std::string text(const Model& m) {
  std::ostringstream out;
  write_text(out, m);
  return out.str();
}

std::string temporary_step(const std::string& tag) {
  return (std::filesystem::temp_directory_path() / fmt::format("brep_matrix_{}_{}.step", ::getpid(), tag)).string();
}

// The checks of one operation; returns the engine's volume.
double check_operation(const Solid& a, const Solid& b, Operation op, double scale,
                       const double* exact, double occt) {
  SCOPED_TRACE(boolean::to_string(op));
  boolean::BooleanOptions one_thread;
  one_thread.threads = 1;
  const Model ours = boolean::combine(op, a, b, one_thread);
  // The same bits on all cores (the intersection: it has every curve the others have).
  if (op == Operation::kIntersection) {
    EXPECT_EQ(text(ours), text(boolean::combine(op, a, b))) << "one thread and all differ";
  }
  for (const Solid& s : ours.solids) {
    for (const Defect& d : check(s)) ADD_FAILURE() << d.message;
  }
  const double v = volume(ours);
  if (exact) {
    EXPECT_NEAR(v, *exact, kClosedFormAgreement * scale) << "closed form " << *exact;
    if (*exact == 0.0) {
      EXPECT_TRUE(ours.solids.empty());
    }
  }
  EXPECT_NEAR(v, occt, kOcctAgreement * scale) << "OCCT's Boolean " << occt;
  if (op != Operation::kDifference) {
    const Model swapped = boolean::combine(op, b, a, one_thread);
    EXPECT_NEAR(volume(swapped), v, kSelfAgreement * scale) << "the arguments swapped";
    EXPECT_EQ(swapped.solids.size(), ours.solids.size());
  }
  if (!ours.solids.empty()) {
    const std::string path = temporary_step(std::to_string(static_cast<int>(op)));
    io::export_model(path, ours);
    const io::OracleCheck step = io::oracle_check_file(path);
    std::filesystem::remove(path);
    EXPECT_TRUE(step.valid) << "BRepCheck on the STEP file";
    for (const std::string& problem : step.problems) ADD_FAILURE() << problem;
    EXPECT_EQ(step.free_edges, 0);
    double read_back = 0.0;
    for (const io::OracleSolid& s : step.solids) read_back += s.volume;
    EXPECT_NEAR(read_back, v, kStepAgreement * scale) << "the STEP file's volume";
  }
  return v;
}

void check_case(const MatrixCase& c) {
  SCOPED_TRACE(c.name);
  const Solid a = stress::make_solid(c.a), b = stress::make_solid(c.b);
  const double va = mass_properties(a).volume, vb = mass_properties(b).volume;
  const double scale = va + vb;
  const TopoDS_Shape oa = test::occt_primitive(c.a), ob = test::occt_primitive(c.b);
  std::array<double, 3> v{};
  const std::optional<std::array<double, 3>> closed = c.exact ? std::optional(c.exact()) : std::nullopt;
  for (int k = 0; k < 3; ++k) {
    const double* exact = closed ? &(*closed)[static_cast<std::size_t>(k)] : nullptr;
    v[static_cast<std::size_t>(k)] =
        check_operation(a, b, kOperations[k], scale, exact, test::occt_boolean_volume(kOperations[k], oa, ob));
  }
  EXPECT_NEAR(v[0] + v[1], va + vb, kSelfAgreement * scale) << "inclusion-exclusion";
  EXPECT_NEAR(v[1] + v[2], va, kSelfAgreement * scale) << "A = (A n B) u (A - B)";
}

void PrintTo(const MatrixCase& c, std::ostream* out) { *out << c.name; }

// One test per pair, so that they spread over the cores.
class BooleanMatrix : public ::testing::TestWithParam<MatrixCase> {};

TEST_P(BooleanMatrix, AllThreeOperationsAgreeAndAreValid) { check_case(GetParam()); }

std::string test_name(const ::testing::TestParamInfo<MatrixCase>& info) {
  std::string out;
  for (const char ch : info.param.name) {
    if (std::isalnum(static_cast<unsigned char>(ch))) out += ch;
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Special, BooleanMatrix, ::testing::ValuesIn(special_cases()), test_name);
INSTANTIATE_TEST_SUITE_P(General, BooleanMatrix, ::testing::ValuesIn(general_cases()), test_name);

}  // namespace
}  // namespace brep
