// OCCT shapes to the engine's Model: faces to trimmed NURBS patches, wires to trim loops,
// shared OCCT edges to shared EdgeIds.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_set>
#include <utility>

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Conic.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomConvert.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <gp_Ax3.hxx>
#include <gp_Pln.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Conic.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"
#include "geom/bounds.hpp"
#include "geom/curve_on_surface.hpp"
#include "geom/reparametrization.hpp"
#include "io_step/edge_index.hpp"
#include "io_step/elementary_surface.hpp"
#include "io_step/face_pcurves.hpp"
#include "io_step/occt_geometry.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::io {

namespace {

const char* surface_type_name(const Handle(Geom_Surface)& s) {
  if (s.IsNull()) return "no surface";
  switch (GeomAdaptor_Surface(s).GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "Bezier surface";
    case GeomAbs_BSplineSurface: return "B-spline surface";
    case GeomAbs_SurfaceOfRevolution: return "surface of revolution";
    case GeomAbs_SurfaceOfExtrusion: return "surface of extrusion";
    case GeomAbs_OffsetSurface: return "offset surface";
    default: return "other surface";
  }
}

// The box of the loops' own points.
geom::Box2 loops_extent(const std::vector<TrimLoop>& loops) {
  geom::Box2 box;
  for (const TrimLoop& loop : loops) {
    for (const TrimSegment& s : loop.segments()) box.extend(geom::extent_box(s.curve));
  }
  return box;
}

// The face's surface as a B-spline restricted to the face's parameter range, in the
// parametrisation its pcurves use; `period_u`, `period_v` get the periods of periodic
// directions (0 otherwise), so that loops can be moved into the domain by whole periods. The
// range is the loops' own box, within the surface's bounds (a whole period where the loops
// span one).
geom::NurbsSurface face_surface(const TopoDS_Face& face, const std::vector<TrimLoop>& loops, double& period_u,
                                double& period_v) {
  // The surface where it is stored, copied once, cut and then moved: BRep_Tool::Surface(face)
  // would copy a located B-spline to move it, and the cut copies it again.
  TopLoc_Location location;
  const Handle(Geom_Surface)& own = BRep_Tool::Surface(face, location);
  if (own.IsNull()) throw Error(ErrorCode::kUnsupported, "the face has no surface");
  Handle(Geom_BSplineSurface) bs = Handle(Geom_BSplineSurface)::DownCast(own);
  if (!bs.IsNull()) bs = Handle(Geom_BSplineSurface)::DownCast(bs->Copy());
  // The loops' own extent is what OCCT's BRepTools::UVBounds computes from the same pcurves
  // (for a plane without stored pcurves it would project every edge once more).
  const geom::Box2 box = loops_extent(loops);
  Standard_Real u0 = box.min.x(), u1 = box.max.x(), v0 = box.min.y(), v1 = box.max.y();
  if (bs.IsNull()) {
    bs = GeomConvert::SurfaceToBSplineSurface(new Geom_RectangularTrimmedSurface(own, u0, u1, v0, v1));
  }
  period_u = bs->IsUPeriodic() ? bs->UPeriod() : 0.0;
  period_v = bs->IsVPeriodic() ? bs->VPeriod() : 0.0;
  Standard_Real su0, su1, sv0, sv1;
  bs->Bounds(su0, su1, sv0, sv1);
  // A whole period stays the B-spline's own: OCCT would normalise a cut into another period.
  face_range(period_u, su0, su1, u0, u1);
  face_range(period_v, sv0, sv1, v0, v1);
  if (u1 > u0 && v1 > v0 && !(u0 == su0 && u1 == su1 && v0 == sv0 && v1 == sv1)) bs->CheckAndSegment(u0, u1, v0, v1);
  if (!location.IsIdentity()) bs->Transform(location.Transformation());
  return from_occt(*bs);
}

// Moves a loop by whole periods so that it lies in the domain [lo, hi] along `axis`.
TrimLoop into_domain(TrimLoop loop, int axis, double period, double lo, double hi) {
  if (!(period > 0.0)) return loop;
  const geom::Box2 box = loop.bounds();
  const double slack = 1e-9 * period;
  if (box.min[axis] >= lo - slack && box.max[axis] <= hi + slack) return loop;
  const double shift = period * std::round((0.5 * (lo + hi) - box.center()[axis]) / period);
  for (TrimSegment& seg : loop.segments()) {
    std::vector<geom::Vec3> points = seg.curve.homogeneous_points();
    for (geom::Vec3& h : points) h[axis] += shift * h[2];
    seg.curve = geom::NurbsCurve2::from_homogeneous(seg.curve.degree(), seg.curve.knots(), std::move(points));
  }
  return loop;
}

// Raised where the engine's own conversion of a face cannot be trusted: the face then goes
// through OCCT's, which rebuilds its pcurves from the 3D edges.
struct LeftToOcct : Error {
  explicit LeftToOcct(const std::string& why) : Error(ErrorCode::kUnsupported, why) {}
};

// How far the pcurve strays from the edge's 3D curve, at the same parameters (OCCT's
// same-parameter property), sampled; 0 where there is nothing to compare.
double pcurve_deviation(const TopoDS_Edge& edge, const Geom2d_Curve& c, const Geom_Surface& surface) {
  if (!BRep_Tool::SameParameter(edge) || BRep_Tool::Degenerated(edge)) return 0.0;
  Standard_Real f, l;
  const Handle(Geom_Curve) c3 = BRep_Tool::Curve(edge, f, l);
  if (c3.IsNull()) return 0.0;
  constexpr int kSamples = 8;
  double worst = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = f + (l - f) * i / kSamples;
    const gp_Pnt2d uv = c.Value(t);
    worst = std::max(worst, surface.Value(uv.X(), uv.Y()).Distance(c3->Value(t)));
  }
  return worst;
}

// The shell's edges: the map their EdgeIds index, and their entries in the solid's table.
struct ShellEdges {
  explicit ShellEdges(const TopoDS_Shape& shell) : index(shell) {}
  EdgeIndex index;
  std::vector<Edge> table;
};

// Where a face's pcurves come from: those stored on its edges (checked against the edges
// within `trusted` where `surface` is set), else for a plane the preimages of the edges' 3D
// curves (BREP files written by OCCT leave a plane's pcurves out, and OCCT would project the
// edge again on every request for one).
struct PcurveSource {
  PcurveSource(const TopoDS_Face& f, const ShellEdges& e, double t) : face(f), stored(f), edges(e), trusted(t) {
    // The surface where it stands (BRep_Tool::Surface(face): a moved copy) only for the
    // checks; a plane's frame is moved by hand.
    if (trusted > 0.0) surface = BRep_Tool::Surface(face);
    TopLoc_Location location;
    const Handle(Geom_Surface)& own = BRep_Tool::Surface(face, location);
    if (!own.IsNull() && GeomAdaptor_Surface(own).GetType() == GeomAbs_Plane) {
      plane = GeomAdaptor_Surface(own).Plane().Position();
      if (!location.IsIdentity()) plane->Transform(location.Transformation());
    }
  }
  const TopoDS_Face& face;
  FacePcurves stored;
  const ShellEdges& edges;
  double trusted;
  Handle(Geom_Surface) surface;
  std::optional<gp_Ax3> plane;
};

std::optional<geom::NurbsCurve2> plane_pcurve(const TopoDS_Edge& edge, const PcurveSource& source) {
  if (!source.plane) return std::nullopt;
  const std::optional<int> index = source.edges.index.find(edge);
  if (!index || !source.edges.table[static_cast<std::size_t>(*index)].curve) return std::nullopt;
  const auto vec = [](const gp_XYZ& p) { return geom::Vec3(p.X(), p.Y(), p.Z()); };
  const gp_Ax3& frame = *source.plane;
  return geom::affine_preimage(vec(frame.Location().XYZ()), vec(frame.XDirection().XYZ()),
                               vec(frame.YDirection().XYZ()), geom::Vec2::Zero(),
                               *source.edges.table[static_cast<std::size_t>(*index)].curve);
}

// Whether the pcurve is a conic (a bottle's thread: an ellipse on a cylinder) and its edge's 3D
// curve not one. Converting a conic gives it the rational arcs' parameter, as converting the
// edge's own conic does; a 3D curve of another kind keeps OCCT's parameter, the conic's angle,
// so the pcurve has to keep it too (fitted_from_occt) for the two to stay same-parameter.
bool conic_over_other_curve(const TopoDS_Edge& edge, const Handle(Geom2d_Curve)& pcurve) {
  Handle(Geom2d_Curve) basis = pcurve;
  while (const Handle(Geom2d_TrimmedCurve) t = Handle(Geom2d_TrimmedCurve)::DownCast(basis)) basis = t->BasisCurve();
  if (Handle(Geom2d_Conic)::DownCast(basis).IsNull()) return false;
  TopLoc_Location location;  // the type only
  Standard_Real f, l;
  Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, location, f, l);
  if (curve.IsNull()) return false;
  while (const Handle(Geom_TrimmedCurve) t = Handle(Geom_TrimmedCurve)::DownCast(curve)) curve = t->BasisCurve();
  return Handle(Geom_Conic)::DownCast(curve).IsNull();
}

// A conic pcurve's scale, for its fit's tolerance: the largest extent of its parameter plane
// it reaches, at least 1 (angles and lengths in the same plane).
double conic_size(const Handle(Geom2d_Curve)& pcurve) {
  const gp_Pnt2d p = pcurve->Value(pcurve->FirstParameter());
  return std::max({1.0, std::abs(p.X()), std::abs(p.Y())});
}

// How far a conic pcurve fitted in its own parameter may stray from it, relative to its scale:
// well below any tolerance a face's trims are held to.
constexpr double kConicFit = 1e-10;

// The pcurve of the oriented edge on the face, as the wire traverses it. A pcurve that strays
// from its 3D edge by more than `source.trusted` at the samples is refused (LeftToOcct):
// some files carry pcurves that only OCCT's re-projection makes agree with their edges.
geom::NurbsCurve2 pcurve(const TopoDS_Edge& edge, PcurveSource& source) {
  const auto oriented = [&](geom::NurbsCurve2 c) {
    return edge.Orientation() == TopAbs_REVERSED ? geom::reversed(c) : c;
  };
  EdgePcurve found = source.stored.find(edge);
  if (found.curve.IsNull()) {
    if (std::optional<geom::NurbsCurve2> c = plane_pcurve(edge, source)) return oriented(std::move(*c));
    found.curve = BRep_Tool::CurveOnSurface(edge, source.face, found.first, found.last);
  }
  const Handle(Geom2d_Curve)& c = found.curve;
  const double f = found.first, l = found.last;
  if (c.IsNull()) throw Error(ErrorCode::kUnsupported, "an edge has no pcurve on the face");
  if (!source.surface.IsNull() && pcurve_deviation(edge, *c, *source.surface) > source.trusted) {
    throw LeftToOcct("a pcurve strays from its edge by more than the edge's tolerance");
  }
  if (conic_over_other_curve(edge, c)) return oriented(fitted_from_occt(c, f, l, kConicFit * conic_size(c)));
  return oriented(trimmed_from_occt(c, f, l));
}

// Whether the face's surface converts to a B-spline in its own parametrisation, so that its
// pcurves stay valid as they are. Analytic surfaces with angular parameters (cylinders,
// spheres, ...) do not: OCCT's NURBS conversion recomputes their pcurves.
bool keeps_parametrisation(const TopoDS_Face& face) {
  TopLoc_Location location;  // the type only: not the moved copy BRep_Tool::Surface(face) makes
  const Handle(Geom_Surface)& s = BRep_Tool::Surface(face, location);
  if (s.IsNull()) return true;  // reported by face_surface
  switch (GeomAdaptor_Surface(s).GetType()) {
    case GeomAbs_Plane:
    case GeomAbs_BezierSurface:
    case GeomAbs_BSplineSurface: return true;
    default: return false;
  }
}

// The face as a NURBS face, and for each of its edges the edge of the original shape it comes
// from (EdgeIds refer to the original shape's edges). Only faces that need it go through
// OCCT's NURBS conversion: it damages the seam pcurves of some B-spline faces.
struct NurbsFace {
  TopoDS_Face face;
  TopTools_DataMapOfShapeShape original_edge;
};

NurbsFace nurbs_face(const TopoDS_Face& face) {
  NurbsFace out;
  if (keeps_parametrisation(face)) {
    out.face = face;
    return out;
  }
  BRepBuilderAPI_NurbsConvert convert(face, true);
  if (!convert.IsDone()) throw Error(ErrorCode::kUnsupported, "OCCT's NURBS conversion failed");
  out.face = TopoDS::Face(convert.Shape());
  for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
    out.original_edge.Bind(convert.ModifiedShape(e.Current()), e.Current());
  }
  return out;
}

// One use of an edge in a wire: the edge as the wire holds it, its pcurve as the wire
// traverses it.
struct EdgeUse {
  TopoDS_Edge edge;
  geom::NurbsCurve2 curve;
};

// How clearly a continuation of a wire must start nearest to where the last edge ends:
// within this fraction of the next nearest candidate's distance and of the wire's size;
// otherwise OCCT's explorer decides.
constexpr double kClearlyNearest = 1e-3;

// The vertices an edge starts and ends at as the wire traverses it (TopExp::FirstVertex and
// LastVertex), as shapes without their locations: composing those was most of the cost of
// chaining a wire, and where two candidates share a vertex the pcurves decide anyway.
std::pair<const TopoDS_TShape*, const TopoDS_TShape*> end_vertices(const TopoDS_Edge& edge) {
  const TopoDS_TShape *from = nullptr, *to = nullptr;
  for (TopoDS_Iterator it(edge, true, false); it.More(); it.Next()) {
    if (it.Value().Orientation() == TopAbs_FORWARD) from = it.Value().TShape().get();
    if (it.Value().Orientation() == TopAbs_REVERSED) to = it.Value().TShape().get();
  }
  return {from, to};
}

// The wire's edges in the order they are traversed: each followed by the edge that starts at
// its end vertex, and where several do (a seam's vertex, a pole's) by the one whose pcurve
// starts where its own ends. OCCT's wire explorer (which computes the face's parameter
// bounds for every wire: a tenth of the import of a .brep file) is left the wires where
// that is not clear-cut (a loop through one vertex twice at one point of the domain).
std::vector<EdgeUse> wire_uses(const TopoDS_Wire& wire, PcurveSource& source) {
  const auto explored = [&] {
    std::vector<EdgeUse> out;
    for (BRepTools_WireExplorer e(wire, source.face); e.More(); e.Next()) {
      out.push_back({e.Current(), pcurve(e.Current(), source)});
    }
    return out;
  };
  std::vector<EdgeUse> stored;
  std::vector<const TopoDS_TShape*> first, last;
  for (TopoDS_Iterator it(wire); it.More(); it.Next()) {
    if (it.Value().ShapeType() != TopAbs_EDGE) return explored();
    const TopoDS_Edge& edge = TopoDS::Edge(it.Value());
    const auto [from, to] = end_vertices(edge);
    if (!from || !to) return explored();
    first.push_back(from);
    last.push_back(to);
    stored.push_back({edge, pcurve(edge, source)});
  }
  if (stored.empty()) return stored;
  // Vertices are told apart by their shapes alone: a continuation must also start near
  // (relative to the wire's size) where the edge ends, or it may be another instance's.
  geom::Box2 ends;
  for (const EdgeUse& use : stored) {
    ends.extend(use.curve.evaluate(use.curve.first_param()));
    ends.extend(use.curve.evaluate(use.curve.last_param()));
  }
  const double near = kClearlyNearest * (ends.max - ends.min).norm();
  std::vector<bool> used(stored.size(), false);
  std::vector<std::size_t> order{0};
  used.front() = true;
  while (order.size() < stored.size()) {
    const std::size_t at = order.back();
    const geom::Vec2 end = stored[at].curve.evaluate(stored[at].curve.last_param());
    std::size_t next = stored.size();
    double nearest = std::numeric_limits<double>::infinity(), second = nearest;
    for (std::size_t k = 0; k < stored.size(); ++k) {
      if (used[k] || first[k] != last[at]) continue;
      const double d = (stored[k].curve.evaluate(stored[k].curve.first_param()) - end).norm();
      if (d < nearest) {
        second = nearest, nearest = d, next = k;
      } else {
        second = std::min(second, d);
      }
    }
    if (next == stored.size() || !(nearest <= kClearlyNearest * second) || !(nearest <= near)) return explored();
    used[next] = true;
    order.push_back(next);
  }
  if (last[order.back()] != first.front()) return explored();
  std::vector<EdgeUse> out;
  for (std::size_t k : order) out.push_back(std::move(stored[k]));
  return out;
}

// The face's wires as loops of its pcurves, in its surface's parameters; `original` gives the
// edges of the imported shape the face's edges stand for (EdgeIds refer to those). With
// `trusted` > 0, pcurves are checked against their edges (see pcurve).
std::vector<TrimLoop> wire_loops(const TopoDS_Face& face, const TopTools_DataMapOfShapeShape& original,
                                 const ShellEdges& edges, double trusted) {
  PcurveSource source(face, edges, trusted);
  std::vector<TrimLoop> loops;
  for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
    std::vector<TrimSegment> segments;
    for (EdgeUse& use : wire_uses(TopoDS::Wire(w.Current()), source)) {
      const TopoDS_Shape* from = original.Seek(use.edge);
      const std::optional<int> index = edges.index.find(from ? TopoDS::Edge(*from) : use.edge);
      segments.push_back({std::move(use.curve), EdgeId{index.value_or(-1)}});
    }
    if (!segments.empty()) loops.emplace_back(std::move(segments));
  }
  if (loops.empty()) throw Error(ErrorCode::kUnsupported, "the face has no wire: an unbounded face on an infinite surface");
  return loops;
}

// The loops' control boxes together.
geom::Box2 loops_box(const std::vector<TrimLoop>& loops) {
  geom::Box2 box = loops.front().bounds();
  for (const TrimLoop& loop : loops) box.extend(loop.bounds());
  return box;
}

// The face's surface as the patch's, its loops in the pcurves' parameters, and the maps from
// those to the patch's.
struct FaceGeometry {
  geom::NurbsSurface surface;
  std::vector<TrimLoop> loops;
  geom::CoordinateMap u, v;
  double period_u = 0.0, period_v = 0.0;
};

// Through the engine's own conversion of the surface where it has one for it (and the
// pcurves agree with their edges within `trusted`), else through OCCT's NURBS conversion of
// the face.
FaceGeometry face_geometry(const TopoDS_Face& face, const ShellEdges& edges, double trusted,
                           bool own_conversion) {
  if (own_conversion && !keeps_parametrisation(face)) {
    std::vector<TrimLoop> loops = wire_loops(face, {}, edges, trusted);
    const geom::Box2 box = loops_box(loops);
    if (std::optional<ElementarySurface> e =
            elementary_surface(BRep_Tool::Surface(face), box.min.x(), box.max.x(), box.min.y(), box.max.y())) {
      return {std::move(e->surface), std::move(loops), e->u, e->v, e->period_u, e->period_v};
    }
  }
  const NurbsFace converted = nurbs_face(face);
  double period_u = 0.0, period_v = 0.0;
  std::vector<TrimLoop> loops = wire_loops(converted.face, converted.original_edge, edges, 0.0);
  geom::NurbsSurface surface = face_surface(converted.face, loops, period_u, period_v);
  return {std::move(surface), std::move(loops), geom::CoordinateMap::identity(), geom::CoordinateMap::identity(),
          period_u, period_v};
}

// How close a pcurve carried to the patch's parameters stays to the exact one, as a fraction
// of the parametric tolerance: well inside it, so that the import adds no error that counts.
constexpr double kPcurveFit = 1e-2;

// `tol`: the engine's linear tolerance (the file's own, often far looser, would blur the
// nesting of nearby loops); `trusted`: how far pcurves may stray from their edges.
TrimmedPatch face_to_patch(const TopoDS_Face& oriented, const ShellEdges& edges, double tol,
                           double trusted, bool own_conversion) {
  // Explored forward, so that loops follow the surface's own orientation (material on the
  // left); the face's orientation becomes the patch's flag.
  FaceGeometry g = face_geometry(TopoDS::Face(oriented.Oriented(TopAbs_FORWARD)), edges, trusted, own_conversion);
  const geom::NurbsSurface& surface = g.surface;
  // Nearly degenerate nets (a tiny speed bound) would turn `tol` into a band as wide as the
  // domain; nesting never needs one wider than a small fraction of it.
  constexpr double kWidestBand = 1e-7;  // of the domain's diagonal
  const double domain = std::hypot(surface.last_u() - surface.first_u(), surface.last_v() - surface.first_v());
  const double uv_tol = std::min(parametric_tolerance(surface, tol), kWidestBand * domain);
  const bool mapped = !g.u.is_identity() || !g.v.is_identity();
  for (TrimLoop& loop : g.loops) {
    // The domain's ends are the same in the pcurves' parameters and the patch's.
    loop = into_domain(std::move(loop), 0, g.period_u, surface.first_u(), surface.last_u());
    loop = into_domain(std::move(loop), 1, g.period_v, surface.first_v(), surface.last_v());
    if (mapped) {
      for (TrimSegment& seg : loop.segments()) seg.curve = geom::mapped_curve(seg.curve, g.u, g.v, kPcurveFit * uv_tol);
    }
  }
  CsgTree2D region;
  try {
    region = CsgTree2D::from_handedness(g.loops, uv_tol);
  } catch (const Error&) {
    // Some writers orient inner wires loosely; nesting alone still defines the region.
    region = CsgTree2D::from_odd_winding(std::move(g.loops), uv_tol);
  }
  return {std::move(g.surface), std::move(region), oriented.Orientation() == TopAbs_REVERSED};
}

// The face through the engine's own conversion of its surface, else (another kind of surface,
// a pcurve the conversion cannot carry to its tolerance, or one that disagrees with its edge)
// through OCCT's.
TrimmedPatch face_to_patch(const TopoDS_Face& oriented, const ShellEdges& edges, double tol,
                           double trusted) {
  try {
    return face_to_patch(oriented, edges, tol, trusted, true);
  } catch (const LeftToOcct&) {
  } catch (const Error& e) {
    if (e.code() != ErrorCode::kNotConverged) throw;
  }
  return face_to_patch(oriented, edges, tol, trusted, false);
}

Edge edge_entry(const TopoDS_Edge& e) {
  Edge out;
  out.degenerate = BRep_Tool::Degenerated(e);
  if (out.degenerate) return out;
  TopLoc_Location location;
  Standard_Real f, l;
  const Handle(Geom_Curve) c = BRep_Tool::Curve(e, location, f, l);
  if (c.IsNull()) return out;
  out.curve = trimmed_from_occt(c, f, l);
  if (!location.IsIdentity()) out.curve = transformed(*out.curve, location.Transformation());
  return out;
}

// `model_tol`: the tolerance the model is held to; pcurves the engine converts itself must
// agree with their edges within half of it at the samples (the rest is the margin for what
// the samples miss: screw.step's torus edges stray 2e-4 at 9 samples, 7.7e-4 at 51, with a
// tolerance of 3e-4).
Solid shell_to_solid(const TopoDS_Shape& shell, int& face_number, const std::string& source,
                     const ImportOptions& options, double model_tol, ImportReport* report) {
  const double trusted = 0.5 * model_tol;
  std::optional<tbb::global_control> limit;
  if (options.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
  ShellEdges edges(shell);
  edges.table.resize(static_cast<std::size_t>(edges.index.size()));
  // Edges first (a plane's pcurves come from its edges' curves), each on its own.
  tbb::parallel_for(std::size_t{0}, edges.table.size(), [&](std::size_t i) {
    edges.table[i] = edge_entry(edges.index.edge(static_cast<int>(i)));
  });
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next()) faces.push_back(TopoDS::Face(f.Current()));
  std::vector<std::optional<TrimmedPatch>> converted(faces.size());
  std::vector<std::optional<Error>> failures(faces.size());
  const auto convert = [&](std::size_t k) {
    const TopoDS_Face& face = faces[k];
    const int number = face_number + static_cast<int>(k);
    try {
      converted[k] = face_to_patch(face, edges, options.tolerance, trusted);
    } catch (const Error& e) {
      failures[k] = Error(e.code(), fmt::format("{}: face {} ({}): {}", source, number,
                                                surface_type_name(BRep_Tool::Surface(face)), e.what()));
    } catch (const Standard_Failure& e) {
      failures[k] = Error(ErrorCode::kUnsupported, fmt::format("{}: face {} ({}): OCCT: {}", source, number,
                                                               surface_type_name(BRep_Tool::Surface(face)),
                                                               e.GetMessageString()));
    }
  };
  tbb::parallel_for(std::size_t{0}, faces.size(), convert);
  // Reported in face order, whatever order the threads finished in.
  std::vector<TrimmedPatch> patches;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if (converted[k]) {
      patches.push_back(std::move(*converted[k]));
      continue;
    }
    if (!options.skip_bad_faces) throw *failures[k];
    if (report) report->skipped_faces.push_back(failures[k]->what());
  }
  face_number += static_cast<int>(faces.size());
  return Solid(std::move(patches), std::move(edges.table));
}

// The largest tolerance OCCT records on the shape's edges and vertices. Each shared shape is
// visited once, and locations are not composed (tolerances do not depend on them): a
// TopExp_Explorer over the vertices would compose them for every use of every vertex.
double shape_tolerance(const TopoDS_Shape& shape) {
  double worst = 0.0;
  std::unordered_set<const TopoDS_TShape*> seen;
  std::vector<TopoDS_Shape> pending{shape};
  while (!pending.empty()) {
    const TopoDS_Shape s = std::move(pending.back());
    pending.pop_back();
    if (s.IsNull() || !seen.insert(s.TShape().get()).second) continue;
    if (s.ShapeType() == TopAbs_EDGE) {
      worst = std::max(worst, BRep_Tool::Tolerance(TopoDS::Edge(s)));
    } else if (s.ShapeType() == TopAbs_VERTEX) {
      worst = std::max(worst, BRep_Tool::Tolerance(TopoDS::Vertex(s)));
      continue;
    }
    for (TopoDS_Iterator it(s, false, false); it.More(); it.Next()) pending.push_back(it.Value());
  }
  return worst;
}

}  // namespace

Model shape_to_model(const TopoDS_Shape& shape, const std::string& source, const ImportOptions& options,
                     ImportReport* report) {
  try {
    Model model;
    model.tolerance = std::max(options.tolerance, shape_tolerance(shape));
    int face_number = 0;
    for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next()) {
      Solid solid = shell_to_solid(s.Current(), face_number, source, options, model.tolerance, report);
      if (!solid.patches().empty()) model.solids.push_back(std::move(solid));  // files hold empty solids too
    }
    for (TopExp_Explorer s(shape, TopAbs_SHELL, TopAbs_SOLID); s.More(); s.Next()) {
      model.open_shells.push_back(shell_to_solid(s.Current(), face_number, source, options, model.tolerance, report));
    }
    TopoDS_Compound loose;
    bool any_loose = false;
    BRep_Builder builder;
    builder.MakeCompound(loose);
    for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SHELL); f.More(); f.Next()) {
      builder.Add(loose, f.Current());
      any_loose = true;
    }
    if (any_loose) model.open_shells.push_back(shell_to_solid(loose, face_number, source, options, model.tolerance, report));
    if (model.solids.empty() && model.open_shells.empty()) {
      throw Error(ErrorCode::kIo, fmt::format("{}: the file holds no faces", source));
    }
    return model;
  } catch (const Standard_Failure& f) {
    throw Error(ErrorCode::kIo, fmt::format("{}: OCCT failed converting it: {}", source, f.GetMessageString()));
  }
}

}  // namespace brep::io
