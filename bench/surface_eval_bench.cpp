// Surface evaluation throughput, the engine against OCCT's Geom_BSplineSurface::D0/D1/D2, on
// identical surfaces and identical (u, v) lists: a bicubic polynomial surface and a rational
// biquadratic one, each with scattered (random) and coherent (row by row) access.
//   surface_eval_bench [--points N] [--repeats R]

#include <cstdlib>
#include <random>
#include <string>

#include <Geom_BSplineSurface.hxx>

#include "bench/bench_harness.hpp"
#include "io_step/occt_geometry.hpp"

using namespace brep;
using geom::Vec3;

namespace {

geom::NurbsSurface make_surface(int degree, int count, bool rational, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2.0);
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
  for (int i = 1; i < count - degree; ++i) knots.push_back(static_cast<double>(i) / (count - degree));
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), 1.0);
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      points.emplace_back(i + 0.3 * coord(rng), j + 0.3 * coord(rng), coord(rng));
      if (rational) weights.push_back(weight(rng));
    }
  }
  return geom::NurbsSurface(degree, degree, knots, knots, count, count, points, weights);
}

std::vector<geom::Vec2> scattered(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<geom::Vec2> uv(n);
  for (auto& p : uv) p = geom::Vec2(unit(rng), unit(rng));
  return uv;
}

std::vector<geom::Vec2> coherent(std::size_t n) {
  const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  std::vector<geom::Vec2> uv;
  for (std::size_t i = 0; i < side; ++i) {
    for (std::size_t j = 0; j < side; ++j) uv.emplace_back((i + 0.5) / side, (j + 0.5) / side);
  }
  return uv;
}

volatile double sink = 0.0;

void run_case(std::vector<bench::Comparison>& rows, const std::string& label, const geom::NurbsSurface& s,
              const std::vector<geom::Vec2>& uv, int repeats) {
  const Handle(Geom_BSplineSurface) o = io::to_occt(s);
  const std::size_t n = uv.size();
  rows.push_back(bench::compare(
      label + " D0", n,
      [&] {
        double acc = 0;
        for (const auto& p : uv) acc += s.evaluate(p.x(), p.y()).x();
        sink = sink + acc;
      },
      [&] {
        double acc = 0;
        gp_Pnt q;
        for (const auto& p : uv) {
          o->D0(p.x(), p.y(), q);
          acc += q.X();
        }
        sink = sink + acc;
      },
      repeats));
  rows.push_back(bench::compare(
      label + " D1", n,
      [&] {
        double acc = 0;
        for (const auto& p : uv) {
          const geom::SurfaceD1 d = s.evaluate_d1(p.x(), p.y());
          acc += d.point.x() + d.du.y() + d.dv.z();
        }
        sink = sink + acc;
      },
      [&] {
        double acc = 0;
        gp_Pnt q;
        gp_Vec du, dv;
        for (const auto& p : uv) {
          o->D1(p.x(), p.y(), q, du, dv);
          acc += q.X() + du.Y() + dv.Z();
        }
        sink = sink + acc;
      },
      repeats));
  rows.push_back(bench::compare(
      label + " D2", n,
      [&] {
        double acc = 0;
        for (const auto& p : uv) {
          const geom::SurfaceD2 d = s.evaluate_d2(p.x(), p.y());
          acc += d.point.x() + d.du.y() + d.dv.z() + d.duu.x() + d.duv.y() + d.dvv.z();
        }
        sink = sink + acc;
      },
      [&] {
        double acc = 0;
        gp_Pnt q;
        gp_Vec du, dv, duu, dvv, duv;
        for (const auto& p : uv) {
          o->D2(p.x(), p.y(), q, du, dv, duu, dvv, duv);
          acc += q.X() + du.Y() + dv.Z() + duu.X() + duv.Y() + dvv.Z();
        }
        sink = sink + acc;
      },
      repeats));
}

}  // namespace

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
  std::size_t points = 200000;
  int repeats = 9;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--points") points = std::strtoul(argv[i + 1], nullptr, 10);
    else if (flag == "--repeats") repeats = std::atoi(argv[i + 1]);
  }
  const geom::NurbsSurface bicubic = make_surface(3, 24, false, 1);
  const geom::NurbsSurface biquadratic = make_surface(2, 24, true, 2);
  fmt::print("surface evaluation: {} (u, v) per run, median of {} runs, single thread\n\n", points, repeats);
  std::vector<bench::Comparison> rows;
  const auto random_uv = scattered(points);
  const auto grid_uv = coherent(points);
  run_case(rows, "bicubic 24x24, scattered", bicubic, random_uv, repeats);
  run_case(rows, "bicubic 24x24, coherent", bicubic, grid_uv, repeats);
  run_case(rows, "rational biquadratic 24x24, scattered", biquadratic, random_uv, repeats);
  run_case(rows, "rational biquadratic 24x24, coherent", biquadratic, grid_uv, repeats);
  bench::print_table(rows);
  return 0;
}
