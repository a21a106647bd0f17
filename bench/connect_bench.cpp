// Smooth connection: the engine's method and Hermite blending against OCCT's loft between the
// same two connection curves (BRepOffsetAPI_ThruSections) and OCCT's filling of every four-sided
// patch between them with G1 constraints to the base faces (BRepOffsetAPI_MakeFilling), on the
// example faces (examples/data/connect_*.btx). G0 and G1 by the engine's measure (measure_contact)
// on every result. Engine times on one thread and on all cores (the two faces are fitted in
// parallel), OCCT's single-threaded; medians. The loft is also given the time the engine took to
// make what it lofts (the curves fitted to the faces). Run: connect_bench [DATA_DIR]

#include <chrono>
#include <string>
#include <vector>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepOffsetAPI_MakeFilling.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepLib.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <fmt/format.h>
#include <tbb/global_control.h>

#include "bench/bench_harness.hpp"
#include "brep/text_format.hpp"
#include "connect/connect.hpp"
#include "connect/thin_plate.hpp"
#include "geom/splitting.hpp"
#include "io_step/occt_geometry.hpp"

using namespace brep;

namespace {

double seconds_of(const std::function<void()>& work, int repeats) { return bench::median_ns(work, repeats) * 1e-9; }

// Runs of each millisecond construction whose median is taken (this VM's speed drifts by 1.5 to
// 2 times between minutes: the runs of a row are close together, and rows alternate).
constexpr int kRepeats = 21;

geom::NurbsSurface as_nurbs(const TopoDS_Face& f) {
  Handle(Geom_BSplineSurface) b = GeomConvert::SurfaceToBSplineSurface(BRep_Tool::Surface(f));
  return io::from_occt(*b);
}

std::vector<geom::NurbsSurface> loft(const connect::ConnectionCurves& curves) {
  BRepOffsetAPI_ThruSections ts(Standard_False, Standard_False, 1e-7);
  for (const auto& base : curves.base) {
    ts.AddWire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(io::to_occt(base.curve)).Edge()).Wire());
  }
  ts.Build();
  std::vector<geom::NurbsSurface> out;
  for (TopExp_Explorer e(ts.Shape(), TopAbs_FACE); e.More(); e.Next()) out.push_back(as_nurbs(TopoDS::Face(e.Current())));
  return out;
}

// The loft an OCCT user would make from the faces alone: each face's trim loop as edges on
// the face, their 3D curves built by OCCT within `tolerance`, lofted.
std::vector<geom::NurbsSurface> loft_of_trims(const std::array<const TrimmedPatch*, 2>& faces, int loop, double tolerance) {
  BRepOffsetAPI_ThruSections ts(Standard_False, Standard_False, tolerance);
  for (const TrimmedPatch* face : faces) {
    const Handle(Geom_BSplineSurface) surface = io::to_occt(face->surface);
    BRepBuilderAPI_MakeWire wire;
    for (const TrimSegment& s : face->region.loop(loop).segments()) {
      TopoDS_Edge e = BRepBuilderAPI_MakeEdge(io::to_occt(s.curve), surface).Edge();
      BRepLib::BuildCurves3d(e, tolerance);
      wire.Add(e);
    }
    ts.AddWire(wire.Wire());
  }
  ts.Build();
  std::vector<geom::NurbsSurface> out;
  for (TopExp_Explorer e(ts.Shape(), TopAbs_FACE); e.More(); e.Next()) out.push_back(as_nurbs(TopoDS::Face(e.Current())));
  return out;
}

// `curves` with the faces' trim loops (one segment each) as their domain curves, over [0, N]
// as measure_contact walks them: the loft of the trims measured against the trims.
connect::ConnectionCurves along_trims(connect::ConnectionCurves curves, const std::array<const TrimmedPatch*, 2>& faces,
                                      int loop) {
  for (std::size_t k = 0; k < 2; ++k) {
    const geom::NurbsCurve2& trim = faces[k]->region.loop(loop).segments().at(0).curve;
    std::vector<double> knots = trim.knots();
    const double first = trim.first_param(), length = trim.last_param() - first;
    for (double& t : knots) t = (t - first) / length * curves.segments;
    curves.base[k].domain_curve =
        geom::NurbsCurve2(trim.degree(), knots, trim.control_points(), trim.is_rational() ? trim.weights() : std::vector<double>{});
  }
  return curves;
}

// One filling per aligned segment: the two curve segments G1 to their (deformed) base faces, the
// two straight sides between their ends C0.
std::vector<geom::NurbsSurface> fillings(const connect::Connection& c, int* failed) {
  // Each curve segment as an edge on its base face (MakeFilling asks the face for the edge's
  // pcurve, so both are built on one surface handle).
  std::array<Handle(Geom_BSplineSurface), 2> surfaces;
  std::array<TopoDS_Face, 2> faces;
  for (int k = 0; k < 2; ++k) {
    surfaces[static_cast<std::size_t>(k)] = io::to_occt(c.bases[static_cast<std::size_t>(k)].surface);
    faces[static_cast<std::size_t>(k)] = BRepBuilderAPI_MakeFace(surfaces[static_cast<std::size_t>(k)], 1e-7).Face();
  }
  std::vector<geom::NurbsSurface> out;
  *failed = 0;
  for (int i = 0; i < c.curves.segments; ++i) {
    try {
      BRepOffsetAPI_MakeFilling fill;
      std::array<TopoDS_Edge, 2> along;
      std::array<std::array<gp_Pnt, 2>, 2> ends;
      for (std::size_t k = 0; k < 2; ++k) {
        const geom::NurbsCurve2 piece = geom::segment(c.curves.base[k].domain_curve, i, i + 1);
        TopoDS_Edge e = BRepBuilderAPI_MakeEdge(io::to_occt(piece), surfaces[k]).Edge();
        BRepLib::BuildCurves3d(e);
        along[k] = e;
        ends[k] = {BRep_Tool::Pnt(TopExp::FirstVertex(e)), BRep_Tool::Pnt(TopExp::LastVertex(e))};
      }
      fill.Add(along[0], faces[0], GeomAbs_G1);
      fill.Add(BRepBuilderAPI_MakeEdge(ends[0][1], ends[1][1]).Edge(), GeomAbs_C0);
      fill.Add(along[1], faces[1], GeomAbs_G1);
      fill.Add(BRepBuilderAPI_MakeEdge(ends[1][0], ends[0][0]).Edge(), GeomAbs_C0);
      fill.Build();
      if (!fill.IsDone()) throw Standard_Failure("not done");
      out.push_back(as_nurbs(TopoDS::Face(fill.Shape())));
    } catch (const Standard_Failure& e) {
      if (*failed == 0) fmt::print("MakeFilling failed on segment {}: {} {}\n", i, e.DynamicType()->Name(), e.GetMessageString());
      ++*failed;
      out.push_back(c.surface);  // counted as failed; measured on the engine's surface
    }
  }
  return out;
}

// The bending and stretching of the surfaces themselves (the shape energy, as the engine's
// metric has it; it depends on the parametrisation, which differs between constructions).
double shape_energy_of(const std::vector<geom::NurbsSurface>& surfaces) {
  double e = 0.0;
  for (const geom::NurbsSurface& s : surfaces) {
    const Eigen::SparseMatrix<double> a = connect::thin_plate_matrix(s, {.bending = 1.0, .stretching = 0.1, .spring = 0.0});
    Eigen::MatrixXd q(s.count_u() * s.count_v(), 3);
    for (int i = 0; i < s.count_u(); ++i) {
      for (int j = 0; j < s.count_v(); ++j) q.row(i * s.count_v() + j) = s.control_point(i, j).transpose();
    }
    e += connect::thin_plate_energy(a, q);
  }
  return e;
}

void row(const std::string& name, double seconds, const connect::Contact& q, double energy) {
  fmt::print("{:<44} {:>10.2f} {:>12.3g} {:>12.3g} {:>12.3g} {:>12.3g} {:>14}\n", name, 1e3 * seconds, q.g0_max, q.g0_rms,
             q.g1_max_degrees, q.g1_median_degrees, energy > 0 ? fmt::format("{:.6g}", energy) : std::string("-"));
}

}  // namespace

int main(int argc, char** argv) {
  brep::keep_freed_memory();  // as the CLI does
  const std::string data = argc > 1 ? argv[1] : "examples/data";
  const Model lower = load_text(data + "/connect_lower.btx", 1e-7);
  const Model upper = load_text(data + "/connect_upper.btx", 1e-7);
  const TrimmedPatch& a = lower.open_shells.at(0).patches().at(0);
  const TrimmedPatch& b = upper.open_shells.at(0).patches().at(0);
  constexpr int kConnectedLoop = 1;  // each face's hole
  const connect::BaseFace ba = connect::base_face(a, kConnectedLoop, 8, "lower");
  const connect::BaseFace bb = connect::base_face(b, kConnectedLoop, 8, "upper");

  connect::ConnectOptions hermite_options;
  hermite_options.method = connect::BlendMethod::kHermite;
  const connect::Connection method = connect::connect_faces(ba, bb);
  const connect::Connection hermite = connect::connect_faces(ba, bb, hermite_options);
  // A run's construction time: its steps without the quality measure (OCCT's constructions are
  // timed without measuring themselves).
  auto construction = [](const connect::StepTimes& t) { return t.curves + t.fitting + t.blends + t.optimisation; };
  // Medians of the whole construction and of its steps, on `threads` threads.
  auto timed = [&](const connect::ConnectOptions& options, int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    std::vector<connect::StepTimes> steps;
    const double total = seconds_of([&] { steps.push_back(connect::connect_faces(ba, bb, options).times); }, kRepeats);
    // The run of median construction time.
    std::sort(steps.begin(), steps.end(), [&](const auto& x, const auto& y) { return construction(x) < construction(y); });
    return std::pair{total, steps[steps.size() / 2]};
  };
  const auto [t_method, steps] = timed({}, 2);
  const auto [t_method_1, steps_1] = timed({}, 1);
  const auto [t_hermite_1, hermite_steps_1] = timed(hermite_options, 1);
  const auto [t_hermite, hermite_steps] = timed(hermite_options, 2);
  // As the seed has it: both faces deformed to hold the curves of step 1 first.
  connect::ConnectOptions deforming;
  deforming.deformation = connect::FaceDeformation::kAlways;
  const connect::Connection deformed = connect::connect_faces(ba, bb, deforming);
  const connect::StepTimes deformed_steps = timed(deforming, 2).second;
  const std::array<geom::NurbsSurface, 2> bases{method.bases[0].surface, method.bases[1].surface};

  std::vector<geom::NurbsSurface> lofted;
  const double t_loft = seconds_of([&] { lofted = loft(method.curves); }, kRepeats);
  // The loft from the method's own input, the faces as given: the curves of step 1, no
  // deformation (it is what makes the faces hold the curves).
  const connect::CurveOptions curve_options{.eps = connect::default_alignment_distance(ba, bb)};
  const connect::ConnectionCurves raw = connect::connection_curves(ba, bb, curve_options);
  const double t_raw_curves = seconds_of([&] { (void)connect::connection_curves(ba, bb, curve_options); }, kRepeats);
  std::vector<geom::NurbsSurface> lofted_raw;
  const double t_loft_raw = seconds_of([&] { lofted_raw = loft(raw); }, kRepeats);
  const std::array<const TrimmedPatch*, 2> faces{&a, &b};
  std::vector<geom::NurbsSurface> lofted_trims;
  const double t_loft_trims = seconds_of([&] { lofted_trims = loft_of_trims(faces, kConnectedLoop, 1e-7); }, kRepeats);
  int failed = 0;
  std::vector<geom::NurbsSurface> filled;
  const double t_fill = seconds_of([&] { filled = fillings(method, &failed); }, 1);

  const double size = connect::connection_size(raw);  // the G0 target is 1e-7 of it
  fmt::print("{} aligned segments; engine times include building, aligning and fitting the curves to the faces; "
             "model size {:.3g}, G0 target {:.2g}\n",
             method.curves.segments, size, 1e-7 * size);
  fmt::print("{:<44} {:>10} {:>12} {:>12} {:>12} {:>12} {:>14}\n", "construction", "ms", "G0 max", "G0 rms",
             "G1 max deg", "G1 median", "energy");
  const connect::Contact method_contact = connect::measure_contact({method.surface}, method.curves, bases);
  const connect::Contact hermite_contact = connect::measure_contact({hermite.surface}, hermite.curves, bases);
  const connect::Contact loft_contact = connect::measure_contact(lofted, method.curves, bases);
  row("engine: the method (w = 0.5), 1 thread", t_method_1, method_contact, method.quality.energy);
  row("engine: the method (w = 0.5), 2 threads", t_method, method_contact, method.quality.energy);
  row("engine: the method, unmeasured, 1 thread", construction(steps_1), method_contact, method.quality.energy);
  row("engine: the method, unmeasured, 2 threads", construction(steps), method_contact, method.quality.energy);
  row("engine: method, faces deformed, unmeasured, 2 t.", construction(deformed_steps),
      connect::measure_contact({deformed.surface}, deformed.curves, {deformed.bases[0].surface, deformed.bases[1].surface}),
      deformed.quality.energy);
  row("engine: Hermite blending, 1 thread", t_hermite_1, hermite_contact, hermite.quality.energy);
  row("engine: Hermite blending, 2 threads", t_hermite, hermite_contact, hermite.quality.energy);
  row("OCCT ThruSections (loft)", t_loft, loft_contact, shape_energy_of(lofted));
  // The method's fitting step also sets up its optimisation: the Hermite run's is the fit alone.
  row("OCCT loft + the engine's curves it lofts, 1 t.", t_loft + hermite_steps_1.curves + hermite_steps_1.fitting, loft_contact,
      shape_energy_of(lofted));
  row("OCCT loft + the engine's curves it lofts, 2 t.", t_loft + hermite_steps.curves + hermite_steps.fitting, loft_contact,
      shape_energy_of(lofted));
  row("OCCT loft of the step-1 curves, faces as given", t_raw_curves + t_loft_raw,
      connect::measure_contact(lofted_raw, raw, {ba.surface, bb.surface}), shape_energy_of(lofted_raw));
  const bool one_segment = a.region.loop(kConnectedLoop).segments().size() == 1 && b.region.loop(kConnectedLoop).segments().size() == 1;
  if (one_segment) {
    row("OCCT loft of the faces' own trims, as given", t_loft_trims,
        connect::measure_contact(lofted_trims, along_trims(raw, faces, kConnectedLoop), {ba.surface, bb.surface}),
        shape_energy_of(lofted_trims));
  }
  const connect::Contact fill_contact = connect::measure_contact(filled, method.curves, bases);
  row(fmt::format("OCCT MakeFilling G1 ({} failed)", failed), t_fill, fill_contact, shape_energy_of(filled));
  // The target: better G1 than either OCCT construction, in less time (the method
  // unmeasured on two threads, as OCCT's rows are timed).
  const double t = construction(steps);
  fmt::print("\ntarget: G1 better than the loft's and the filling's: {}; time against the loft {:.2f}x (the loft of the "
             "faces' own trims {:.2f}x), against the filling {:.4f}x (below 1 is faster)\n",
             method_contact.g1_max_degrees < std::min(loft_contact.g1_max_degrees, fill_contact.g1_max_degrees) ? "yes" : "no",
             t / t_loft, t / t_loft_trims, t / t_fill);
  fmt::print("\nthe method's steps (ms), median run:  curves      fitting  blends  optimisation  quality\n");
  for (const auto& [name, s] : {std::pair{"1 thread", steps_1}, std::pair{"2 threads", steps}}) {
    fmt::print("{:<36} {:>7.2f} {:>12.2f} {:>7.2f} {:>13.2f} {:>8.2f}\n", name, 1e3 * s.curves, 1e3 * s.fitting,
               1e3 * s.blends, 1e3 * s.optimisation, 1e3 * s.quality);
  }
  fmt::print("{:<36} {:>7.2f} {:>12.2f} {:>7.2f} {:>13.2f} {:>8.2f}\n", "Hermite, 1 thread", 1e3 * hermite_steps_1.curves,
             1e3 * hermite_steps_1.fitting, 1e3 * hermite_steps_1.blends, 1e3 * hermite_steps_1.optimisation,
             1e3 * hermite_steps_1.quality);
  return 0;
}
