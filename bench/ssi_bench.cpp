// Surface/surface intersection: the engine's ssi::intersect (subdivision, marching, fitted curve
// and pcurves with measured deviations) against OCCT's GeomAPI_IntSS at 1e-7 on the same exact
// NURBS surfaces, with the accuracy each achieves: the largest distance from points sampled on
// its curves to the farther of the two surfaces.
#include <GeomAPI_IntSS.hxx>
#include <fmt/format.h>

#include "bench/bench_harness.hpp"
#include "geom/closest_point.hpp"
#include "geom/revolution.hpp"
#include "io_step/occt_geometry.hpp"
#include "ssi/ssi.hpp"
#include "tests/support/analytic_surfaces.hpp"

namespace {

using brep::geom::NurbsSurface;
using brep::geom::Vec3;

struct Case {
  std::string name;
  NurbsSurface a, b;
};

double farther(const NurbsSurface& a, const NurbsSurface& b, const Vec3& p) {
  return std::max(brep::geom::closest_point(a, p).distance, brep::geom::closest_point(b, p).distance);
}

double engine_accuracy(const Case& c, const brep::ssi::SsiResult& r) {
  double worst = 0.0;
  for (const auto& br : r.branches) {
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    for (int k = 0; k <= 200; ++k) worst = std::max(worst, farther(c.a, c.b, br.curve.evaluate(t0 + (t1 - t0) * k / 200)));
  }
  return worst;
}

double occt_accuracy(const Case& c, const GeomAPI_IntSS& s) {
  double worst = 0.0;
  for (int i = 1; i <= s.NbLines(); ++i) {
    const Handle(Geom_Curve)& line = s.Line(i);
    const double t0 = line->FirstParameter(), t1 = line->LastParameter();
    for (int k = 0; k <= 200; ++k) {
      const gp_Pnt p = line->Value(t0 + (t1 - t0) * k / 200);
      worst = std::max(worst, farther(c.a, c.b, Vec3(p.X(), p.Y(), p.Z())));
    }
  }
  return worst;
}

}  // namespace

int main() {
  brep::keep_freed_memory();  // as the CLI does
  using namespace brep;
  std::vector<Case> cases;
  cases.push_back({"sphere r2 / sphere r1.5 (tilted)", geom::sphere_surface(Vec3::Zero(), 2.0),
                   test::tilted_sphere(Vec3(2, 0, 0), 1.5, Vec3(0.3, 0.4, 0.5))});
  cases.push_back({"torus R3 r1 / sphere r3", test::torus_surface(Vec3::Zero(), 3.0, 1.0),
                   test::tilted_sphere(Vec3::Zero(), 3.0, Vec3(1, 0, 0))});
  cases.push_back({"cylinder r0.5 / cylinder r1, perpendicular",
                   test::cylinder_surface(Vec3(0, 0, -2), Vec3::UnitZ(), 0.5, 0.0, 4.0),
                   test::cylinder_surface(Vec3(-2, 0, 0), Vec3::UnitX(), 1.0, 0.0, 4.0)});
  std::vector<bench::Comparison> rows;
  std::vector<std::string> accuracy;
  for (const Case& c : cases) {
    const Handle(Geom_Surface) oa = io::to_occt(c.a), ob = io::to_occt(c.b);
    ssi::SsiResult ours;
    GeomAPI_IntSS theirs;
    rows.push_back(bench::compare(
        c.name, 1, [&] { ours = ssi::intersect(c.a, c.b); }, [&] { theirs.Perform(oa, ob, 1e-7); }, 9));
    accuracy.push_back(fmt::format("{:<44} engine {} curves, {:.2e} | OCCT {} lines, {:.2e}", c.name,
                                   ours.branches.size(), engine_accuracy(c, ours),
                                   theirs.IsDone() ? theirs.NbLines() : -1, occt_accuracy(c, theirs)));
  }
  bench::print_table(rows);
  fmt::print("\nlargest distance from the curves to the farther surface (model units):\n");
  for (const std::string& line : accuracy) fmt::print("{}\n", line);
}
