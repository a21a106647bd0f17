// Boolean operations: the engine's boolean::combine against OCCT's BRepAlgoAPI_Fuse / _Common /
// _Cut on the same solids (the engine's exact NURBS primitives converted to OCCT shapes), single
// threaded both, then the engine on all cores; with each side's volume error against the closed
// form where one exists.
#include <cmath>
#include <numbers>
#include <optional>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <fmt/format.h>

#include "bench/bench_harness.hpp"
#include "boolean/boolean.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "io_step/occt_shape.hpp"

namespace {

using brep::geom::Vec3;
const double kPi = std::numbers::pi;

struct Case {
  std::string name;
  brep::Solid a, b;
  std::optional<double> exact[3];  // union, intersection, difference
};

brep::Placement at(const Vec3& origin, const Vec3& axis = Vec3::UnitZ(), const Vec3& ref = Vec3::UnitX()) {
  brep::Placement p;
  p.origin = origin;
  p.axis = axis;
  p.ref_direction = ref;
  return p;
}

double occt_volume(const TopoDS_Shape& s) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(s, props, 1e-9);  // adaptive, as the oracle measures
  return props.Mass();
}

TopoDS_Shape occt_boolean(int op, const TopoDS_Shape& a, const TopoDS_Shape& b) {
  switch (op) {
    case 0: return BRepAlgoAPI_Fuse(a, b).Shape();
    case 1: return BRepAlgoAPI_Common(a, b).Shape();
    default: return BRepAlgoAPI_Cut(a, b).Shape();
  }
}

std::string error_of(double v, const std::optional<double>& exact) {
  return exact ? fmt::format("{:.1e}", std::abs(v - *exact) / std::max(1.0, std::abs(*exact))) : std::string("-");
}

}  // namespace

int main() {
  brep::keep_freed_memory();  // as the CLI does
  using namespace brep;
  brep::io::silence_occt();
  std::vector<Case> cases;
  {
    // Two spheres: the lens and its complements.
    const double r1 = 1.0, r2 = 0.9;
    const Vec3 c(1.2, 0.1, -0.05);
    const double d = c.norm();
    const double lens = kPi * std::pow(r1 + r2 - d, 2) *
                        (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
    const double va = 4.0 / 3.0 * kPi, vb = 4.0 / 3.0 * kPi * r2 * r2 * r2;
    cases.push_back({"sphere / sphere", make_sphere(r1), make_sphere(r2, at(c)), {va + vb - lens, lens, va - lens}});
  }
  {
    const double half = 2.0 / 3.0 * kPi * 0.8 * 0.8 * 0.8;
    cases.push_back({"box / sphere", make_box(Vec3(2, 2, 2)), make_sphere(0.8, at(Vec3(1, 1, 2))),
                     {8.0 + half, half, 8.0 - half}});
  }
  {
    const double hole = kPi * 0.25 * 2.0, cyl = kPi * 0.25 * 4.0;
    cases.push_back({"box / cylinder (drilled)", make_box(Vec3(2, 2, 2)), make_cylinder(0.5, 4.0, at(Vec3(1, 1, -1))),
                     {8.0 + cyl - hole, hole, 8.0 - hole}});
  }
  cases.push_back({"cylinder / cylinder, perpendicular", make_cylinder(1.0, 4.0, at(Vec3(0, 0, -2))),
                   make_cylinder(0.5, 4.0, at(Vec3(-2, 0, 0), Vec3::UnitX(), Vec3::UnitY())), {}});
  std::vector<bench::Comparison> rows, parallel;
  std::vector<std::string> accuracy;
  for (const Case& c : cases) {
    const TopoDS_Shape sa = io::solid_to_shape(c.a, 1e-7, 0, true), sb = io::solid_to_shape(c.b, 1e-7, 1, true);
    for (int op = 0; op < 3; ++op) {
      const auto operation = static_cast<boolean::Operation>(op);
      const std::string name = fmt::format("{} {}", c.name, boolean::to_string(operation));
      Model ours;
      TopoDS_Shape theirs;
      boolean::BooleanOptions one;
      one.threads = 1;
      rows.push_back(bench::compare(
          name, 1, [&] { ours = boolean::combine(operation, c.a, c.b, one); },
          [&] { theirs = occt_boolean(op, sa, sb); }, 5));
      boolean::BooleanOptions all;
      parallel.push_back(bench::compare(
          name, 1, [&] { ours = boolean::combine(operation, c.a, c.b, all); },
          [&] { theirs = occt_boolean(op, sa, sb); }, 5));
      double v = 0.0;
      for (const Solid& s : ours.solids) v += mass_properties(s).volume;
      const double w = occt_volume(theirs);
      accuracy.push_back(fmt::format("{:<48} engine {:.12f} ({}) | OCCT {:.12f} ({})", name, v,
                                     error_of(v, c.exact[op]), w, error_of(w, c.exact[op])));
    }
  }
  fmt::print("single-threaded both:\n");
  bench::print_table(rows);
  fmt::print("\nengine on all cores, OCCT single-threaded:\n");
  bench::print_table(parallel);
  fmt::print("\nvolumes (relative error against the closed form):\n");
  for (const std::string& line : accuracy) fmt::print("{}\n", line);
}
