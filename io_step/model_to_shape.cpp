// The engine's Model to OCCT shapes: patches to faces (one per island of the CSG tree, with its
// lakes), trim loops to wires, shared EdgeIds to shared edges, segment ends to shared vertices.
// Built with BRep_Builder from the model's own geometry, no sewing: the topology is the model's,
// but for an edge cut in two where OCCT's wire-nesting check needs it (wire_starts.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>

#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopLoc_Location.hxx>
#include <gp_Pnt2d.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <fmt/format.h>
#include <gp_Pnt.hxx>

#include "base/error.hpp"
#include "brep/shell_components.hpp"
#include "geom/bounds.hpp"
#include "geom/reparametrization.hpp"
#include "io_step/loop_separation.hpp"
#include "io_step/pinched_loops.hpp"
#include "io_step/same_parameter_edges.hpp"
#include "io_step/shell_nesting.hpp"
#include "io_step/wire_starts.hpp"
#include "io_step/occt_geometry.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::io {

namespace {

using geom::Vec2;
using geom::Vec3;

// Segment ends are numbered 2k (start) and 2k + 1 (end) for the k-th segment of the solid.
class SegmentIndex {
 public:
  explicit SegmentIndex(const Solid& solid) {
    for (int p = 0; p < static_cast<int>(solid.patches().size()); ++p) {
      const CsgTree2D& region = solid.patch(p).region;
      for (int l = 0; l < region.size(); ++l) {
        for (int s = 0; s < static_cast<int>(region.loop(l).segments().size()); ++s) {
          index_[{p, l, s}] = static_cast<int>(uses_.size());
          uses_.push_back({p, l, s});
        }
      }
    }
  }
  int count() const { return static_cast<int>(uses_.size()); }
  int of(const SegmentUse& u) const { return index_.at(u); }
  const SegmentUse& use(int k) const { return uses_[static_cast<std::size_t>(k)]; }

 private:
  std::map<SegmentUse, int> index_;
  std::vector<SegmentUse> uses_;
};

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(n)) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[static_cast<std::size_t>(i)] != i) {
      parent_[static_cast<std::size_t>(i)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(i)])];
      i = parent_[static_cast<std::size_t>(i)];
    }
    return i;
  }
  void join(int a, int b) { parent_[static_cast<std::size_t>(find(a))] = find(b); }

 private:
  std::vector<int> parent_;
};

Vec3 image(const geom::NurbsSurface& s, const geom::NurbsCurve2& c, bool at_end) {
  const Vec2 uv = c.evaluate(at_end ? c.last_param() : c.first_param());
  return s.evaluate(uv.x(), uv.y());
}

Vec3 image(const Solid& solid, const SegmentUse& u, bool at_end) {
  return image(solid.patch(u.patch).surface, solid.segment(u).curve, at_end);
}

// The shared vertices: segment ends joined along loops (one segment's end is the next one's
// start) and across edges (an end meets the twin's start or end, by direction).
std::vector<int> vertex_classes(const Solid& solid, const SegmentIndex& index) {
  UnionFind classes(2 * index.count());
  for (int k = 0; k < index.count(); ++k) {
    const SegmentUse& u = index.use(k);
    const int n = static_cast<int>(solid.patch(u.patch).region.loop(u.loop).segments().size());
    classes.join(2 * k + 1, 2 * index.of({u.patch, u.loop, (u.segment + 1) % n}));
  }
  for (const Edge& e : solid.edges()) {
    if (e.uses.empty()) continue;
    const int first = index.of(e.uses.front());
    if (e.degenerate) classes.join(2 * first, 2 * first + 1);
    for (std::size_t i = 1; i < e.uses.size(); ++i) {
      const int other = index.of(e.uses[i]);
      const bool same = runs_like_first_use(solid, e, e.uses[i]);
      classes.join(2 * first, 2 * other + (same ? 0 : 1));
      classes.join(2 * first + 1, 2 * other + (same ? 1 : 0));
    }
  }
  std::vector<int> out(static_cast<std::size_t>(2 * index.count()));
  for (int i = 0; i < 2 * index.count(); ++i) out[static_cast<std::size_t>(i)] = classes.find(i);
  return out;
}

// `trim(u)`: the pcurve the use is written with.
template <class Trim>
std::map<int, TopoDS_Vertex> make_vertices(const Solid& solid, const SegmentIndex& index,
                                           const std::vector<int>& classes, double tol, const Trim& trim) {
  std::map<int, std::vector<Vec3>> points;
  for (int i = 0; i < 2 * index.count(); ++i) {
    const SegmentUse& u = index.use(i / 2);
    points[classes[static_cast<std::size_t>(i)]].push_back(image(solid.patch(u.patch).surface, trim(u), i % 2 == 1));
  }
  BRep_Builder builder;
  std::map<int, TopoDS_Vertex> out;
  for (const auto& [key, ps] : points) {
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : ps) mean += p;
    mean /= static_cast<double>(ps.size());
    double spread = 0.0;
    for (const Vec3& p : ps) spread = std::max(spread, (p - mean).norm());
    TopoDS_Vertex v;
    builder.MakeVertex(v, gp_Pnt(mean.x(), mean.y(), mean.z()), std::max(tol, 2.0 * spread));
    out[key] = v;
  }
  return out;
}

// The edge's 3D curve oriented like its first use, or none (it is then built from a pcurve).
std::optional<geom::NurbsCurve3> oriented_curve(const Solid& solid, const Edge& e) {
  if (!e.curve || e.uses.empty()) return e.curve;
  const geom::NurbsCurve3& c = *e.curve;
  const SegmentUse& u = e.uses.front();
  const Vec3 a = image(solid, u, false), b = image(solid, u, true);
  const Vec3 c0 = c.evaluate(c.first_param()), c1 = c.evaluate(c.last_param());
  // An open edge: match the ends.
  constexpr double kClosed = 1e-6;  // of the curve's extent: ends closer than this make a closed edge
  if ((a - b).norm() > kClosed * geom::control_box(c).diagonal()) {
    const double forward = (c0 - a).norm() + (c1 - b).norm(), backward = (c0 - b).norm() + (c1 - a).norm();
    return forward <= backward ? c : geom::reversed(c);
  }
  // A closed edge: compare the directions at the start.
  const geom::NurbsCurve2& p = solid.segment(u).curve;
  const Vec2 uv = p.evaluate(p.first_param()), duv = p.derivative(p.first_param(), 1);
  const geom::SurfaceD1 d = solid.patch(u.patch).surface.evaluate_d1(uv.x(), uv.y());
  const Vec3 along = d.du * duv.x() + d.dv * duv.y();
  return along.dot(c.derivative(c.first_param(), 1)) >= 0.0 ? c : geom::reversed(c);
}

struct ShapeEdge {
  TopoDS_Edge edge;
  double first = 0.0, last = 1.0;  // the edge's parameter range
  // The range of the curve it runs on: the edge's own, or the whole edge's for a piece of it.
  double curve_first = 0.0, curve_last = 1.0;
};

// A segment of a trim loop as a wire runs it.
struct WireUse {
  int edge = -1;
  bool forward = true;  // along the edge's direction
  std::size_t loop = 0, segment = 0;  // its pcurve: FacePlan::pcurves[loop][segment]
};

// One face to be built: an island of a patch with its lakes, the pcurves it is written with
// and its wires.
struct FacePlan {
  int patch = -1;
  std::vector<std::vector<geom::NurbsCurve2>> pcurves;  // [loop][segment]
  std::vector<std::vector<WireUse>> wires;
};

class SolidBuilder {
 public:
  SolidBuilder(const Solid& solid, double tol, int solid_number)
      : solid_(solid), index_(solid), tol_(tol), number_(solid_number) {}

  // One shell per set of patches linked by edges (a solid with voids has several).
  std::vector<TopoDS_Shell> build() {
    std::vector<std::optional<geom::NurbsCurve3>> curves;
    for (const Edge& e : solid_.edges()) curves.push_back(oriented_curve(solid_, e));
    exact_ = same_parameter_edges(solid_, curves, tol_);
    for (const auto& [edge, exact] : exact_) curves[static_cast<std::size_t>(edge)] = exact.curve;
    classes_ = vertex_classes(solid_, index_);
    vertices_ = make_vertices(solid_, index_, classes_, tol_, [&](const SegmentUse& u) -> const geom::NurbsCurve2& { return trim(u); });
    const auto vertex_at = [&](const SegmentUse& u, bool end) { return vertices_.at(vertex_class(u, end)); };
    for (std::size_t i = 0; i < curves.size(); ++i) edges_.push_back(make_edge(solid_.edges()[i], curves[i], vertex_at));
    std::vector<std::vector<FacePlan>> components;
    for (const std::vector<int>& component : shell_components(solid_)) {
      auto& plans = components.emplace_back();
      for (const int p : component) {
        for (FacePlan& plan : plan_faces(p, vertex_at)) plans.push_back(std::move(plan));
      }
    }
    for (auto& plans : components) {
      for (FacePlan& plan : plans) start_wires(plan);
    }
    std::vector<TopoDS_Shell> shells;
    for (const auto& plans : components) {
      TopoDS_Shell shell;
      builder_.MakeShell(shell);
      for (const FacePlan& plan : plans) builder_.Add(shell, make_face(plan));
      shells.push_back(shell);
    }
    return shells;
  }

 private:
  // The pcurve a use is written with: the model's, or its exact same-parameter replacement.
  const geom::NurbsCurve2& trim(const SegmentUse& u) const {
    const TrimSegment& seg = solid_.segment(u);
    if (seg.edge.valid()) {
      if (const auto it = exact_.find(seg.edge.index); it != exact_.end()) return it->second.pcurves.at(u);
    }
    return seg.curve;
  }

  // `curve`: the edge's 3D curve oriented like its first use, if it has one.
  template <class VertexAt>
  ShapeEdge make_edge(const Edge& e, const std::optional<geom::NurbsCurve3>& curve, const VertexAt& vertex_at) {
    ShapeEdge out;
    if (e.uses.empty()) return out;
    const SegmentUse& first = e.uses.front();
    if (curve) {
      builder_.MakeEdge(out.edge, to_occt(*curve), tol_);
      out.first = curve->first_param(), out.last = curve->last_param();
    } else {
      builder_.MakeEdge(out.edge);
      const geom::NurbsCurve2& p = trim(first);
      out.first = p.first_param(), out.last = p.last_param();
    }
    out.curve_first = out.first, out.curve_last = out.last;
    builder_.Add(out.edge, vertex_at(first, false).Oriented(TopAbs_FORWARD));
    builder_.Add(out.edge, vertex_at(first, true).Oriented(TopAbs_REVERSED));
    builder_.Range(out.edge, out.first, out.last);
    builder_.Degenerated(out.edge, e.degenerate);
    return out;
  }

  // The pcurve of a use in the edge's own direction, on the range of the edge's curve.
  Handle(Geom2d_BSplineCurve) pcurve(const ShapeEdge& se, const geom::NurbsCurve2& c, bool forward) const {
    const geom::NurbsCurve2 oriented = forward ? c : geom::reversed(c);
    return to_occt(geom::reparametrized(oriented, se.curve_first, se.curve_last));
  }

  // A segment not tied to an edge (an open boundary) gets an edge of its own.
  template <class VertexAt>
  int edge_of(const TrimSegment& seg, const SegmentUse& u, const VertexAt& vertex_at) {
    if (seg.edge.valid()) return seg.edge.index;
    Edge lone;
    lone.uses.push_back(u);
    edges_.push_back(make_edge(lone, std::nullopt, vertex_at));
    return static_cast<int>(edges_.size()) - 1;
  }

  bool forward_in_edge(int edge, const SegmentUse& u) const {
    if (edge >= static_cast<int>(solid_.edges().size())) return true;  // a lone edge
    const Edge& e = solid_.edges()[static_cast<std::size_t>(edge)];
    return e.uses.front() == u || runs_like_first_use(solid_, e, u);
  }

  template <class VertexAt>
  std::vector<FacePlan> plan_faces(int p, const VertexAt& vertex_at) {
    const TrimmedPatch& patch = solid_.patch(p);
    std::vector<FacePlan> plans;
    for (int island = 0; island < patch.region.size(); ++island) {
      const CsgNode& node = patch.region.nodes()[static_cast<std::size_t>(island)];
      if (!node.island()) continue;
      FacePlan& plan = plans.emplace_back();
      plan.patch = p;
      std::vector<int> loops{island};
      loops.insert(loops.end(), node.children.begin(), node.children.end());
      std::vector<std::vector<const geom::NurbsCurve2*>> trims;
      for (int l : loops) {
        auto& loop = trims.emplace_back();
        const int n = static_cast<int>(patch.region.loop(l).segments().size());
        for (int s = 0; s < n; ++s) loop.push_back(&trim({p, l, s}));
      }
      const double ptol = parametric_tolerance(patch.surface, tol_);
      plan.pcurves = separated_loops(trims, ptol);
      for (std::size_t i = 0; i < loops.size(); ++i) {
        const int l = loops[i];
        const auto& segments = patch.region.loop(l).segments();
        std::vector<WireUse> loop_uses;
        std::vector<SegmentStart> starts;
        for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
          const SegmentUse u{p, l, s};
          const TrimSegment& seg = segments[static_cast<std::size_t>(s)];
          const int edge = edge_of(seg, u, vertex_at);
          loop_uses.push_back({edge, forward_in_edge(edge, u), i, static_cast<std::size_t>(s)});
          starts.push_back({vertex_class(u, false), seg.start()});
        }
        for (const std::vector<int>& simple : split_pinched_loop(starts, ptol)) {
          auto& wire = plan.wires.emplace_back();
          for (const int s : simple) wire.push_back(loop_uses[static_cast<std::size_t>(s)]);
        }
      }
    }
    return plans;
  }

  // The fraction of a use's pcurve (in its own direction) at edge parameter t, and back.
  double use_fraction(const WireUse& w, double t) const {
    const ShapeEdge& se = edges_[static_cast<std::size_t>(w.edge)];
    const double f = (t - se.first) / (se.last - se.first);
    return w.forward ? f : 1.0 - f;
  }
  double edge_param(const WireUse& w, double fraction) const {
    const ShapeEdge& se = edges_[static_cast<std::size_t>(w.edge)];
    return se.first + (w.forward ? fraction : 1.0 - fraction) * (se.last - se.first);
  }

  // Each wire started where OCCT's nesting check probes a point clear of the other wires
  // (wire_starts.hpp), cutting its first edge in two where that is the only way.
  void start_wires(FacePlan& plan) {
    if (plan.wires.size() < 2) return;
    std::vector<WireTrims> trims;
    for (const auto& wire : plan.wires) {
      WireTrims& t = trims.emplace_back();
      for (const WireUse& w : wire) {
        t.trims.push_back(&plan.pcurves[w.loop][w.segment]);
        auto& cuts = t.cuts.emplace_back();
        if (const auto it = pieces_.find(w.edge); it != pieces_.end()) {
          cuts.push_back(use_fraction(w, edges_[static_cast<std::size_t>(it->second[0])].last));
        }
      }
    }
    const std::vector<WireStart> starts = wire_starts(solid_.patch(plan.patch).surface, trims, Precision::Confusion());
    for (std::size_t i = 0; i < plan.wires.size(); ++i) {
      auto& wire = plan.wires[i];
      const WireStart& start = starts[i];
      if (start.cut) {
        const WireUse& w = wire[start.first];
        const geom::NurbsCurve2& c = plan.pcurves[w.loop][w.segment];
        const Vec2 uv = c.evaluate(c.first_param() + *start.cut * (c.last_param() - c.first_param()));
        cut_edge(w.edge, edge_param(w, *start.cut), solid_.patch(plan.patch).surface.evaluate(uv.x(), uv.y()));
      }
      std::rotate(wire.begin(), wire.begin() + static_cast<std::ptrdiff_t>(start.first), wire.end());
    }
  }

  // The edge replaced in every wire by two pieces on its curve, split at parameter t, where
  // its curve passes (or, without one, where its pcurve passes `on_pcurve`).
  void cut_edge(int edge, double t, const Vec3& on_pcurve) {
    const ShapeEdge whole = edges_[static_cast<std::size_t>(edge)];
    Standard_Real f, l;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(whole.edge, f, l);
    const gp_Pnt at = curve.IsNull() ? gp_Pnt(on_pcurve.x(), on_pcurve.y(), on_pcurve.z()) : curve->Value(t);
    TopoDS_Vertex middle;
    builder_.MakeVertex(middle, at, tol_);
    TopoDS_Vertex v0, v1;
    TopExp::Vertices(whole.edge, v0, v1);
    std::array<int, 2> pieces{};
    for (int k = 0; k < 2; ++k) {
      ShapeEdge piece = whole;
      if (curve.IsNull()) {
        builder_.MakeEdge(piece.edge);
      } else {
        builder_.MakeEdge(piece.edge, curve, tol_);
      }
      (k == 0 ? piece.last : piece.first) = t;
      builder_.Add(piece.edge, (k == 0 ? v0 : middle).Oriented(TopAbs_FORWARD));
      builder_.Add(piece.edge, (k == 0 ? middle : v1).Oriented(TopAbs_REVERSED));
      builder_.Range(piece.edge, piece.first, piece.last);
      pieces[static_cast<std::size_t>(k)] = static_cast<int>(edges_.size());
      edges_.push_back(piece);
    }
    pieces_[edge] = pieces;
  }

  // The edges a use runs, in its direction: the edge, or its two pieces.
  std::vector<std::pair<int, bool>> run_edges(const WireUse& w) const {
    const auto it = pieces_.find(w.edge);
    if (it == pieces_.end()) return {{w.edge, w.forward}};
    const auto& [a, b] = it->second;
    if (w.forward) return {{a, true}, {b, true}};
    return {{b, false}, {a, false}};
  }

  TopoDS_Face make_face(const FacePlan& plan) {
    const TrimmedPatch& patch = solid_.patch(plan.patch);
    // One surface per face: OCCT keys an edge's pcurves by surface, and two islands of one
    // patch can share an edge (a region cut by the seam) with a pcurve on each side.
    const Handle(Geom_Surface) surface = to_occt(patch.surface);
    TopoDS_Face face;
    builder_.MakeFace(face, surface, tol_);
    // Pcurves first, per edge, so that a seam gets both of its pcurves in one call.
    std::map<int, std::vector<std::pair<bool, const geom::NurbsCurve2*>>> uses;
    for (const auto& wire : plan.wires) {
      for (const WireUse& w : wire) {
        for (const auto& [edge, forward] : run_edges(w)) uses[edge].push_back({forward, &plan.pcurves[w.loop][w.segment]});
      }
    }
    for (const auto& [edge, on_face] : uses) attach_pcurves(edge, on_face, face, plan.patch);
    for (const auto& w : plan.wires) {
      TopoDS_Wire wire;
      builder_.MakeWire(wire);
      for (const WireUse& use : w) {
        for (const auto& [edge, forward] : run_edges(use)) {
          builder_.Add(wire, edges_[static_cast<std::size_t>(edge)].edge.Oriented(forward ? TopAbs_FORWARD : TopAbs_REVERSED));
        }
      }
      wire.Closed(true);
      builder_.Add(face, wire);
    }
    return TopoDS::Face(patch.reversed ? face.Reversed() : face);
  }

  void attach_pcurves(int edge, const std::vector<std::pair<bool, const geom::NurbsCurve2*>>& on_face,
                      const TopoDS_Face& face, int p) {
    const ShapeEdge& se = edges_[static_cast<std::size_t>(edge)];
    if (on_face.size() == 1) {
      builder_.UpdateEdge(se.edge, pcurve(se, *on_face[0].second, on_face[0].first), face, tol_);
    } else if (on_face.size() == 2 && on_face[0].first != on_face[1].first) {
      // A seam: OCCT takes the pcurve of the forward use first.
      const auto& f = on_face[0].first ? on_face[0] : on_face[1];
      const auto& r = on_face[0].first ? on_face[1] : on_face[0];
      builder_.UpdateEdge(se.edge, pcurve(se, *f.second, true), pcurve(se, *r.second, false), face, tol_);
    } else {
      throw Error(ErrorCode::kUnsupported,
                  fmt::format("solid {} patch {}: edge {} is used {} times by one face in the same direction", number_, p,
                              edge, on_face.size()));
    }
    // A piece of an edge runs on part of the curves: its range again, now that it has them.
    if (se.first != se.curve_first || se.last != se.curve_last) builder_.Range(se.edge, se.first, se.last);
  }

  int vertex_class(const SegmentUse& u, bool end) const {
    return classes_[static_cast<std::size_t>(2 * index_.of(u) + (end ? 1 : 0))];
  }

  const Solid& solid_;
  SegmentIndex index_;
  std::vector<int> classes_;  // per segment end (SegmentIndex numbering), its vertex
  double tol_;
  int number_;
  BRep_Builder builder_;
  std::map<int, TopoDS_Vertex> vertices_;
  std::map<int, SameParameterEdge> exact_;  // by edge index
  std::vector<ShapeEdge> edges_;
  std::map<int, std::array<int, 2>> pieces_;  // an edge cut in two: its pieces, in its direction
};

// The largest distance between the edge's 3D curve and its image through each of its pcurves
// at the same parameter, sampled more densely than BRepCheck does; infinity when a pcurve's
// range does not match the edge's.
double same_parameter_deviation(const TopoDS_Edge& edge, const Handle(Geom_Curve)& curve, double f, double l) {
  constexpr int kSamples = 64;
  double worst = 0.0;
  TopLoc_Location location;
  for (int k = 1;; ++k) {
    Handle(Geom2d_Curve) pcurve;
    Handle(Geom_Surface) surface;
    Standard_Real pf, pl;
    BRep_Tool::CurveOnSurface(edge, pcurve, surface, location, pf, pl, k);
    if (pcurve.IsNull()) break;
    if (pf != f || pl != l) return std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSamples; ++i) {
      const double t = f + (l - f) * i / kSamples;
      const gp_Pnt2d uv = pcurve->Value(t);
      worst = std::max(worst, curve->Value(t).Distance(surface->Value(uv.X(), uv.Y()).Transformed(location.Transformation())));
    }
  }
  return worst;
}

// Every pcurve must agree with its edge's 3D curve at the same parameter, as OCCT requires.
// Where they already do within the model's tolerance `loose` (imported models, exact images),
// nothing changes but the edge's tolerance. Elsewhere (twin pcurves parametrised
// independently, edges without a 3D curve) OCCT builds the 3D curve and re-approximates the
// pcurves, within `tight` where it can, so that the geometry moves as little as it can.
void finish_edges(const TopoDS_Shape& shape, double tight, double loose) {
  BRep_Builder builder;
  constexpr double kMargin = 1.5;  // over the sampled deviation, for what lies between samples
  for (TopExp_Explorer x(shape, TopAbs_EDGE); x.More(); x.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(x.Current());
    if (BRep_Tool::Degenerated(edge)) continue;
    Standard_Real f, l;
    Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, f, l);
    if (!curve.IsNull()) {
      const double deviation = same_parameter_deviation(edge, curve, f, l);
      if (deviation <= loose) {
        builder.UpdateEdge(edge, std::max(tight, kMargin * deviation));
        continue;
      }
    } else {
      BRepLib::BuildCurve3d(edge, tight);
    }
    builder.SameRange(edge, false);
    builder.SameParameter(edge, false);
    BRepLib::SameParameter(edge, tight);
    if (!BRep_Tool::SameParameter(edge)) BRepLib::SameParameter(edge, loose);
  }
  BRepLib::UpdateTolerances(shape);
}

// The shell with its faces in the same cyclic order from face `first` on.
TopoDS_Shell started_at(const TopoDS_Shell& shell, int first) {
  std::vector<TopoDS_Shape> faces;
  for (TopoDS_Iterator it(shell); it.More(); it.Next()) faces.push_back(it.Value());
  BRep_Builder builder;
  TopoDS_Shell out;
  builder.MakeShell(out);
  for (std::size_t k = 0; k < faces.size(); ++k) builder.Add(out, faces[(k + static_cast<std::size_t>(first)) % faces.size()]);
  out.Closed(shell.Closed());
  return out;
}

// OCCT's BRepCheck_Solid tests each later shell's nesting point against every earlier shell with
// its classifier, which misjudges a point now and then (shell_nesting.hpp): a file we wrote
// would fail OCCT's own check. Where rays confirm the nesting at that point but the classifier
// says outside, the shell is started at another face, the first whose point both judge where it
// should be (inside the outer shell, outside another void); where the rays find the point
// outside (a void that is not inside), nothing changes and the check fails as it should.
void started_where_occt_classifies_it(std::vector<TopoDS_Shell>& shells) {
  // Other faces tried: each try classifies by every earlier shell and casts rays, and a
  // misjudged point is rare (one void in some 2,800 stress cases).
  constexpr int kMostStarts = 16;
  if (shells.size() < 2) return;
  BRep_Builder builder;
  std::vector<std::unique_ptr<BRepClass3d_SolidClassifier>> classifiers;
  for (const TopoDS_Shell& shell : shells) {
    TopoDS_Solid alone;
    builder.MakeSolid(alone);
    builder.Add(alone, shell);
    classifiers.push_back(std::make_unique<BRepClass3d_SolidClassifier>(alone));
    classifiers.back()->PerformInfinitePoint(RealSmall());
  }
  std::vector<bool> hole;
  for (auto& c : classifiers) hole.push_back(c->State() == TopAbs_IN);
  // Whether shell j's point p is where it should be for shell i: by OCCT's classifier, by rays.
  auto classified = [&](std::size_t i, const NestingPoint& p) {
    classifiers[i]->Perform(p.point, p.tolerance);
    return classifiers[i]->State() != TopAbs_OUT;
  };
  auto by_rays = [&](std::size_t i, const NestingPoint& p) { return in_shell_solid_by_rays(shells[i], hole[i], p); };
  for (std::size_t j = 1; j < shells.size(); ++j) {
    const std::optional<NestingPoint> p = nesting_point(shells[j]);
    if (!p) continue;
    bool misjudged = false, confirmed = true;
    for (std::size_t i = 0; i < j; ++i) {
      if (classified(i, *p)) continue;
      misjudged = true;
      confirmed = confirmed && by_rays(i, *p);
    }
    if (!misjudged || !confirmed) continue;
    int faces = 0;
    for (TopoDS_Iterator it(shells[j]); it.More(); it.Next()) ++faces;
    for (int first = 1; first < std::min(faces, kMostStarts + 1); ++first) {
      const TopoDS_Shell candidate = started_at(shells[j], first);
      const std::optional<NestingPoint> q = nesting_point(candidate);
      bool good = q.has_value();
      for (std::size_t i = 0; i < j && good; ++i) good = classified(i, *q) && by_rays(i, *q);
      if (!good) continue;
      shells[j] = candidate;
      break;
    }
  }
}

}  // namespace

TopoDS_Shape solid_to_shape(const Solid& solid, double tol, int solid_number, bool closed) {
  const double tight = std::min(tol, Tolerance{}.linear);
  std::vector<TopoDS_Shell> shells = SolidBuilder(solid, tight, solid_number).build();
  BRep_Builder builder;
  for (TopoDS_Shell& shell : shells) {
    finish_edges(shell, tight, tol);
    shell.Closed(closed);
  }
  if (!closed && shells.size() == 1) return shells.front();
  if (!closed) {
    TopoDS_Compound out;
    builder.MakeCompound(out);
    for (const TopoDS_Shell& shell : shells) builder.Add(out, shell);
    return out;
  }
  started_where_occt_classifies_it(shells);
  TopoDS_Solid out;
  builder.MakeSolid(out);
  for (const TopoDS_Shell& shell : shells) builder.Add(out, shell);
  return out;
}

TopoDS_Shape model_to_shape(const Model& model) {
  try {
    BRep_Builder builder;
    TopoDS_Compound out;
    builder.MakeCompound(out);
    int number = 0;
    for (const Solid& s : model.solids) builder.Add(out, solid_to_shape(s, model.tolerance, number++, true));
    for (const Solid& s : model.open_shells) builder.Add(out, solid_to_shape(s, model.tolerance, number++, false));
    return out;
  } catch (const Standard_Failure& f) {
    throw Error(ErrorCode::kUnsupported, fmt::format("OCCT failed building the shape: {}", f.GetMessageString()));
  }
}

}  // namespace brep::io
