// Points per second of point membership classification: the engine's SolidClassifier against
// OCCT's BRepClass3d_SolidClassifier (loaded once, then Perform per point) on the same solids
// (the engine's, converted exactly) and the same random points in each solid's box.
#include <random>
#include <string>

#include <BRepClass3d_SolidClassifier.hxx>
#include <fmt/format.h>
#include <gp_Pnt.hxx>

#include "bench/bench_harness.hpp"
#include "brep/primitives.hpp"
#include "io_step/import.hpp"
#include "io_step/occt_shape.hpp"
#include "pmc/classify.hpp"

namespace {

using brep::geom::Vec3;

std::vector<Vec3> points_in_box(const brep::Solid& s, int n) {
  brep::geom::Box3 box;
  for (const auto& p : s.patches()) {
    for (const auto& h : p.surface.homogeneous_points()) box.extend(Vec3(h.head<3>() / h[3]));
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back(box.min + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.extent()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
  int count = 2000;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--points" && i + 1 < argc) {
      count = std::stoi(argv[++i]);
    } else {
      files.push_back(a);
    }
  }
  std::vector<std::pair<std::string, brep::Solid>> solids = {
      {"sphere (NURBS)", brep::make_sphere(1.0)},
      {"torus", brep::make_torus(2.0, 0.5)},
      {"box", brep::make_box(Vec3(1, 2, 3))},
      {"blob (bicubic)", brep::make_blob(1.0, 0.2, 7)},
  };
  for (const std::string& f : files) {
    brep::Model m = brep::io::import_model(f);
    if (!m.solids.empty()) solids.emplace_back(f.substr(f.find_last_of('/') + 1), m.solids[0]);
  }
  std::vector<brep::bench::Comparison> single, parallel;
  for (const auto& [name, solid] : solids) {
    const std::vector<Vec3> points = points_in_box(solid, count);
    const double tol = 1e-7;
    const brep::pmc::SolidClassifier engine(solid, {tol});
    const TopoDS_Shape shape = brep::io::solid_to_shape(solid, tol, 0, true);
    BRepClass3d_SolidClassifier occt(shape);
    int agree = 0;
    const auto occt_run = [&] {
      for (const Vec3& p : points) {
        occt.Perform(gp_Pnt(p.x(), p.y(), p.z()), tol);
        agree += occt.State() == TopAbs_IN;
      }
    };
    single.push_back(brep::bench::compare(name + ", 1 thread", points.size(),
                                          [&] { agree += static_cast<int>(engine.classify(points, 1).size()); },
                                          occt_run, 3));
    parallel.push_back(brep::bench::compare(name + ", all cores", points.size(),
                                            [&] { agree += static_cast<int>(engine.classify(points, 0).size()); },
                                            occt_run, 3));
    (void)agree;
  }
  fmt::print("{} points per solid; per point:\n", count);
  brep::bench::print_table(single);
  brep::bench::print_table(parallel);
}
