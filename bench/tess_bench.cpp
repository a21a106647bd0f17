// Tessellation: the engine's tess::tessellate against OCCT's BRepMesh_IncrementalMesh on the
// same solids (OCCT meshes the shape the engine exports, face for face), at equal achieved
// deflection: OCCT meshes at a deflection, the deviation of its mesh is measured with the
// engine's own measure (seven points per triangle, Newton onto the exact surface from the
// triangle's UV nodes), and the engine then meshes with that measured value as its tolerance.
// Prints triangles, measured deviations, median times single-threaded, triangles per second.

#include <optional>

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <fmt/format.h>

#include "bench/bench_harness.hpp"
#include "bench/bench_models.hpp"
#include "boolean/boolean.hpp"
#include "brep/primitives.hpp"
#include "brep/text_format.hpp"
#include "io_step/import.hpp"
#include "io_step/occt_shape.hpp"
#include "tess/deviation.hpp"
#include "tess/tessellate.hpp"

namespace {

using namespace brep;

constexpr double kAngle = 0.5;  // OCCT's default angular deflection, used by both

// OCCT's per-face triangulations as one engine mesh (vertices unshared, as OCCT has them),
// keeping each node's UV so that the same deviation measure applies.
std::optional<tess::Mesh> occt_mesh(const TopoDS_Shape& shape, std::size_t faces_expected) {
  tess::Mesh mesh;
  int face = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next(), ++face) {
    const TopoDS_Face& f = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(f, loc);
    if (tri.IsNull() || !tri->HasUVNodes()) return std::nullopt;
    const int base = mesh.vertex_count();
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(loc.Transformation());
      const gp_Pnt2d uv = tri->UVNode(i);
      mesh.positions.emplace_back(p.X(), p.Y(), p.Z());
      mesh.face_vertices.push_back({base + i - 1, face, geom::Vec2(uv.X(), uv.Y()), geom::Vec3::Zero()});
    }
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      mesh.triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
      mesh.triangle_corners.push_back({base + a - 1, base + b - 1, base + c - 1});
      mesh.triangle_faces.push_back(face);
    }
  }
  if (static_cast<std::size_t>(face) != faces_expected) return std::nullopt;
  return mesh;
}

struct Case {
  std::string name;
  Model model;
  double occt_deflection;
};

void run(const Case& c) {
  const TopoDS_Shape shape = io::model_to_shape(c.model);
  const auto surfaces = tess::face_surfaces(c.model);
  auto occt = [&] {
    BRepTools::Clean(shape);
    BRepMesh_IncrementalMesh mesher(shape, c.occt_deflection, false, kAngle, false);
  };
  occt();
  const std::optional<tess::Mesh> theirs = occt_mesh(shape, surfaces.size());
  if (!theirs) {
    fmt::print("{}: OCCT's faces do not match the model's one for one; skipped\n", c.name);
    return;
  }
  const tess::Deviation occt_dev = tess::deviation(*theirs, surfaces);
  tess::TessOptions options;
  options.chord_tolerance = occt_dev.max;
  options.angle_tolerance = kAngle;
  options.threads = 1;
  tess::Mesh ours;
  auto engine = [&] { ours = tess::tessellate(c.model, options); };
  engine();
  const tess::Deviation our_dev = tess::deviation(ours, surfaces);
  const bench::Comparison cmp = bench::compare(c.name, 1, engine, occt, 7);
  options.threads = 0;
  const double all_cores = bench::median_ns(engine, 5);
  const tess::MeshTopology top = tess::topology(ours);
  fmt::print("{:<26} OCCT {:>7} tris dev {:.3g} {:>8.2f} ms | engine {:>7} tris dev {:.3g} {:>8.2f} ms ({:.2f} ms all cores) "
             "{:>5.2f}x | {:.2f} M tris/s | closed {}\n",
             c.name, theirs->triangle_count(), occt_dev.max, cmp.occt_ns * 1e-6, ours.triangle_count(), our_dev.max,
             cmp.engine_ns * 1e-6, all_cores * 1e-6, cmp.occt_ns / cmp.engine_ns,
             ours.triangle_count() / (cmp.engine_ns * 1e-9) * 1e-6, top.closed() && top.oriented() ? "yes" : "no");
}

}  // namespace

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
  const std::string root = argc > 1 ? argv[1] : ".";
  io::silence_occt();
  std::vector<Case> cases;
  cases.push_back({"NURBS sphere r=1 @1e-3", bench::single(make_sphere(1.0)), 1e-3});
  cases.push_back({"NURBS sphere r=1 @1e-4", bench::single(make_sphere(1.0)), 1e-4});
  cases.push_back({"torus 2/0.5 @1e-3", bench::single(make_torus(2.0, 0.5)), 1e-3});
  if (auto demo = bench::demo_result(root)) cases.push_back({"drilled blob (demo) @1e-3", std::move(*demo), 1e-3});
  for (const char* sample : {"occ/Pump_Nut.brep", "occ/Motor-c.brep", "occ/Top.brep"}) {
    try {
      Model m = io::import_model(std::string("/usr/share/opencascade/data/") + sample);
      cases.push_back({sample, std::move(m), 0.05});
    } catch (const std::exception& e) {
      fmt::print("{}: {}\n", sample, e.what());
    }
  }
  fmt::print("tessellation, single-threaded medians; the engine meshes at OCCT's measured deviation\n");
  for (const Case& c : cases) run(c);
  return 0;
}
