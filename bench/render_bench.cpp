// Ray tracing: primary rays per second at 800x600 (one sample per pixel) on the Boolean demo's
// result and on sample solids, single-threaded and on all cores. There is no OCCT counterpart
// for exact ray tracing of trimmed NURBS (its ray tracer works on triangulations), so the target
// is absolute: at least one million primary rays per second per core on the demo's result.

#include <fmt/format.h>

#include "base/memory_policy.hpp"
#include "bench/bench_models.hpp"
#include "boolean/boolean.hpp"
#include "brep/primitives.hpp"
#include "brep/text_format.hpp"
#include "io_step/import.hpp"
#include "io_step/occt_shape.hpp"
#include "render/render.hpp"

namespace {

using namespace brep;

void run(const std::string& name, const Model& model) {
  render::RenderOptions options;
  options.samples = 1;
  double best_single = 0.0, best_all = 0.0;
  long rays = 0;
  int leaves = 0;
  double scene = 0.0;
  // The best of three runs each: the machine's other load only ever slows a run down.
  for (int r = 0; r < 3; ++r) {
    render::RenderStats stats;
    options.threads = 1;
    render::render(model, options, &stats);
    best_single = std::max(best_single, stats.rays / stats.seconds);
    rays = stats.rays;
    leaves = stats.leaves;
    scene = stats.scene_seconds;
    options.threads = 0;
    render::render(model, options, &stats);
    best_all = std::max(best_all, stats.rays / stats.seconds);
  }
  fmt::print("{:<28} {:>8} rays {:>6} leaves (scene {:>6.1f} ms) | 1 thread {:>6.2f} M rays/s | all cores {:>6.2f} M rays/s\n",
             name, rays, leaves, scene * 1e3, best_single * 1e-6, best_all * 1e-6);
}

}  // namespace

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
  const std::string root = argc > 1 ? argv[1] : ".";
  io::silence_occt();
  fmt::print("primary rays at 800x600, one sample per pixel (background rays included)\n");
  if (auto demo = bench::demo_result(root)) run("drilled blob (the demo)", *demo);
  run("NURBS sphere", bench::single(make_sphere(1.0)));
  run("torus", bench::single(make_torus(2.0, 0.5)));
  for (const char* sample : {"occ/Pump_Nut.brep", "occ/Motor-c.brep"}) {
    try {
      run(sample, io::import_model(std::string("/usr/share/opencascade/data/") + sample));
    } catch (const std::exception& e) {
      fmt::print("{}: {}\n", sample, e.what());
    }
  }
  return 0;
}
