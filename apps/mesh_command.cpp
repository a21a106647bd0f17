// brep mesh IN -o OUT: a watertight triangle mesh of a model, within a chord and an angle
// tolerance of the exact surfaces.

#include <chrono>
#include <numbers>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/model_files.hpp"
#include "tess/deviation.hpp"
#include "tess/mesh_files.hpp"
#include "tess/tessellate.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep mesh IN -o OUT [--tol T] [--angle DEG] [--ascii] [--threads N] [--json]

Tessellates every face of IN (formats: {}) and writes one indexed mesh to OUT, in the format
of its extension: {}.
Every edge is discretised once for both faces, so a closed solid gives a closed, consistently
oriented mesh; vertex normals come from the exact surfaces.
  --tol T        largest distance from the mesh to the exact surfaces, in model units
                 [1e-3 of the bounding-box diagonal]
  --angle DEG    largest angle between a triangle and the exact normals at its corners [20]
  --ascii        ASCII STL instead of binary
  --threads N    faces in parallel; 0 for all cores [0]
  --json         print the mesh's figures as JSON
Prints triangles, vertices, whether the mesh is closed and oriented, its volume against the
exact one, and the deviation measured at seven points of every triangle.
OUT is written under a temporary name and renamed: a failure leaves no half-written file.
)";

}  // namespace

int mesh_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--tol", "--angle", "--threads"}, {"--help", "--json", "--ascii"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats(), mesh_formats());
    return kExitOk;
  }
  a.require_positional(1, "IN");
  const std::optional<std::string> output = a.value("-o");
  if (!output) throw UsageError("expected -o OUT");
  if (!tess::mesh_format_of(*output)) {
    throw UsageError(fmt::format("'{}' is not a mesh file: the extension must be one of {}", *output, mesh_formats()));
  }
  tess::TessOptions options;
  options.chord_tolerance = a.number("--tol", 0.0);
  if (a.value("--tol") && !(options.chord_tolerance > 0.0)) throw UsageError("option '--tol' must be positive");
  const double degrees = a.number("--angle", 20.0);
  if (!(degrees > 0.0 && degrees < 90.0)) throw UsageError("option '--angle' must be between 0 and 90 degrees");
  options.angle_tolerance = degrees * std::numbers::pi / 180.0;
  const long threads = a.integer("--threads", 0);
  if (threads < 0) throw UsageError("option '--threads' must not be negative");
  options.threads = static_cast<int>(threads);

  const Model model = load_model(a.positional()[0], Tolerance{}.linear, false, &err);
  tess::TessStats stats;
  const auto start = std::chrono::steady_clock::now();
  const tess::Mesh mesh = mesh_of(model, a.positional()[0], options, &stats);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  tess::write_mesh(*output, mesh, {a.flag("--ascii"), model.length_unit});

  const tess::MeshTopology topology = tess::topology(mesh);
  const tess::Deviation deviation = tess::deviation(mesh, tess::face_surfaces(model));
  const double mesh_volume = tess::volume(mesh);
  if (a.flag("--json")) {
    JsonWriter j(out);
    j.begin_object();
    j.key("triangles").value(mesh.triangle_count()).key("vertices").value(mesh.vertex_count());
    j.key("faces").value(stats.faces).key("milliseconds").value(ms);
    j.key("chord_tolerance").value(stats.chord_tolerance).key("angle_degrees").value(degrees);
    j.key("closed").value(topology.closed()).key("oriented").value(topology.oriented());
    j.key("boundary_edges").value(topology.boundary_edges).key("non_manifold_edges").value(topology.non_manifold_edges);
    j.key("volume").value(mesh_volume).key("area").value(tess::area(mesh));
    j.key("max_deviation").value(deviation.max).key("mean_deviation").value(deviation.mean);
    j.key("faces_at_vertex_limit").value(stats.faces_at_vertex_limit);
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format("{}: {} triangles, {} vertices from {} faces in {:.1f} ms\n", a.positional()[0],
                       mesh.triangle_count(), mesh.vertex_count(), stats.faces, ms);
    out << fmt::format("closed: {}, oriented: {}", topology.closed() ? "yes" : "no", topology.oriented() ? "yes" : "no");
    if (!topology.closed()) out << fmt::format(" ({} boundary, {} non-manifold edges)", topology.boundary_edges, topology.non_manifold_edges);
    out << fmt::format("\nvolume: {:.9g}\ndeviation: max {:.3g}, mean {:.3g} (tolerance {:.3g})\n", mesh_volume,
                       deviation.max, deviation.mean, stats.chord_tolerance);
    if (stats.faces_at_vertex_limit > 0) {
      out << fmt::format("warning: {} faces stopped refining at the vertex limit\n", stats.faces_at_vertex_limit);
    }
    out << fmt::format("wrote {}\n", *output);
  }
  return kExitOk;
}

}  // namespace brep::cli
