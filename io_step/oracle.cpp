#include "io_step/oracle.hpp"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_BooleanOperation.hxx>
#include <BRepCheck.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <BRepCheck_Status.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Solid.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomConvert.hxx>
#include <GeomInt_IntSS.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Geom_Curve.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <fmt/format.h>
#include <algorithm>
#include <atomic>
#include <optional>
#include <sstream>

#include "base/budget.hpp"
#include "base/error.hpp"
#include "io_step/occt_geometry.hpp"
#include "io_step/occt_shape.hpp"
#include "io_step/shell_nesting.hpp"

namespace brep::io {

namespace {

std::vector<OracleSolid> solids_of(const TopoDS_Shape& shape) {
  std::vector<OracleSolid> out;
  constexpr double kRelativeAccuracy = 1e-9;
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next()) {
    OracleSolid o;
    for (TopExp_Explorer f(s.Current(), TopAbs_FACE); f.More(); f.Next()) ++o.faces;
    if (o.faces == 0) continue;
    GProp_GProps volume, area;
    BRepGProp::VolumeProperties(s.Current(), volume, kRelativeAccuracy);
    BRepGProp::SurfaceProperties(s.Current(), area, kRelativeAccuracy);
    o.volume = volume.Mass();
    o.area = area.Mass();
    out.push_back(o);
  }
  return out;
}

int free_edges(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape faces_of;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of);
  int n = 0;
  for (int i = 1; i <= faces_of.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(faces_of.FindKey(i));
    if (BRep_Tool::Degenerated(e)) continue;
    const TopTools_ListOfShape& faces = faces_of(i);
    if (faces.Extent() == 1 && BRep_Tool::IsClosed(e, TopoDS::Face(faces.First()))) continue;  // a seam
    if (faces.Extent() < 2) ++n;
  }
  return n;
}

std::vector<std::string> problems(const BRepCheck_Analyzer& analyzer, const TopoDS_Shape& shape) {
  std::vector<std::string> out;
  const auto report = [&](TopAbs_ShapeEnum type, const char* name) {
    int index = 0;
    for (TopExp_Explorer x(shape, type); x.More(); x.Next(), ++index) {
      const Handle(BRepCheck_Result) r = analyzer.Result(x.Current());
      if (r.IsNull()) continue;
      for (BRepCheck_ListIteratorOfListOfStatus it(r->Status()); it.More(); it.Next()) {
        if (it.Value() == BRepCheck_NoError) continue;
        std::ostringstream status;
        BRepCheck::Print(it.Value(), status);
        std::string text = status.str();
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        out.push_back(fmt::format("{} {}: {}", name, index, text));
      }
    }
  };
  report(TopAbs_VERTEX, "vertex");
  report(TopAbs_EDGE, "edge");
  report(TopAbs_WIRE, "wire");
  report(TopAbs_FACE, "face");
  report(TopAbs_SHELL, "shell");
  report(TopAbs_SOLID, "solid");
  return out;
}

// BRepCheck_Solid calls a solid SubshapeNotInShape when its classifier takes one shell's point
// for outside another (shell_nesting.hpp), and it misjudges now and then. True where rays
// confirm every nesting that check tests: then its verdict is overruled.
bool shells_nest_by_rays(const TopoDS_Shape& solid) {
  struct Shell {
    TopoDS_Shape shape;
    bool hole = false;
    NestingPoint point;
  };
  std::vector<Shell> shells;
  for (TopoDS_Iterator it(solid); it.More(); it.Next()) {
    if (it.Value().ShapeType() != TopAbs_SHELL || !BRep_Tool::IsClosed(it.Value())) continue;
    Shell sh;
    sh.shape = it.Value();
    BRep_Builder builder;
    TopoDS_Solid alone;
    builder.MakeSolid(alone);
    builder.Add(alone, sh.shape);
    BRepClass3d_SolidClassifier classifier(alone);
    classifier.PerformInfinitePoint(RealSmall());
    sh.hole = classifier.State() == TopAbs_IN;
    const std::optional<NestingPoint> point = nesting_point(sh.shape);
    if (!point) return false;
    sh.point = *point;
    shells.push_back(sh);
  }
  for (std::size_t i = 0; i < shells.size(); ++i) {
    for (std::size_t j = i + 1; j < shells.size(); ++j) {
      if (!in_shell_solid_by_rays(shells[i].shape, shells[i].hole, shells[j].point)) return false;
    }
  }
  return true;
}

OracleCheck check_shape(const TopoDS_Shape& shape) {
  OracleCheck out;
  const BRepCheck_Analyzer analyzer(shape);
  out.valid = analyzer.IsValid();
  if (!out.valid) out.problems = problems(analyzer, shape);
  const bool only_nesting = !out.valid && !out.problems.empty() &&
                            std::all_of(out.problems.begin(), out.problems.end(), [](const std::string& p) {
                              return p.rfind("solid ", 0) == 0 && p.find("BRepCheck_SubshapeNotInShape") != std::string::npos;
                            });
  if (only_nesting) {
    bool confirmed = true;
    for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More() && confirmed; s.Next()) {
      const Handle(BRepCheck_Result) r = analyzer.Result(s.Current());
      if (r.IsNull()) continue;
      bool flagged = false;
      for (BRepCheck_ListIteratorOfListOfStatus it(r->Status()); it.More(); it.Next()) {
        flagged = flagged || it.Value() == BRepCheck_SubshapeNotInShape;
      }
      if (flagged) confirmed = shells_nest_by_rays(s.Current());
    }
    if (confirmed) {
      out.valid = true;
      out.overruled = std::move(out.problems);
      out.problems.clear();
    }
  }
  out.free_edges = free_edges(shape);
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) ++out.faces;
  out.solids = solids_of(shape);
  return out;
}

Containment containment(TopAbs_State s) {
  switch (s) {
    case TopAbs_IN: return Containment::kIn;
    case TopAbs_OUT: return Containment::kOut;
    default: return Containment::kOn;
  }
}

// OCCT's algorithms ask their progress indicator whether to stop: this one says yes once the
// time is up, which is how an OCCT Boolean gets a time limit.
class DeadlineProgress : public Message_ProgressIndicator {
 public:
  explicit DeadlineProgress(double seconds) : budget_(Budget::of(seconds)) {}
  bool ran_out() const { return ran_out_; }

 protected:
  Standard_Boolean UserBreak() override {
    if (budget_.time_passed()) ran_out_ = true;
    return ran_out_;
  }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

 private:
  Budget budget_;
  std::atomic<bool> ran_out_{false};
};

}  // namespace

std::vector<OracleSolid> oracle_solids(const std::string& path) { return solids_of(read_shape(path)); }

OracleCheck oracle_check_file(const std::string& path) { return check_shape(read_shape(path)); }

OracleCheck oracle_check(const Model& model) { return check_shape(model_to_shape(model)); }

std::vector<Containment> oracle_classify(const Solid& solid, double tol, const std::vector<geom::Vec3>& points) {
  const TopoDS_Shape shape = solid_to_shape(solid, tol, 0, true);
  BRepClass3d_SolidClassifier classifier(shape);
  std::vector<Containment> out;
  out.reserve(points.size());
  for (const geom::Vec3& p : points) {
    classifier.Perform(gp_Pnt(p.x(), p.y(), p.z()), tol);
    out.push_back(containment(classifier.State()));
  }
  return out;
}

Model oracle_boolean(OracleOperation op, const Solid& a, const Solid& b, double tol, double time_limit) {
  try {
    const TopoDS_Shape sa = solid_to_shape(a, tol, 0, true), sb = solid_to_shape(b, tol, 1, true);
    Handle(DeadlineProgress) progress = new DeadlineProgress(time_limit);
    TopoDS_Shape result;
    const auto run = [&](BRepAlgoAPI_BooleanOperation&& algo) {
      TopTools_ListOfShape arguments, tools;
      arguments.Append(sa);
      tools.Append(sb);
      algo.SetArguments(arguments);
      algo.SetTools(tools);
      algo.Build(progress->Start());
      if (progress->ran_out()) {
        throw Error(ErrorCode::kNotConverged, fmt::format("OCCT's Boolean was still running after {:g} s", time_limit));
      }
      if (!algo.IsDone() || algo.HasErrors()) throw Error(ErrorCode::kNotConverged, "OCCT's Boolean failed");
      result = algo.Shape();
    };
    switch (op) {
      case OracleOperation::kUnion: run(BRepAlgoAPI_Fuse()); break;
      case OracleOperation::kIntersection: run(BRepAlgoAPI_Common()); break;
      case OracleOperation::kDifference: run(BRepAlgoAPI_Cut()); break;
    }
    return shape_to_model(result, "OCCT's Boolean result", ImportOptions{tol, false}, nullptr);
  } catch (const Standard_Failure& f) {
    throw Error(ErrorCode::kNotConverged, fmt::format("OCCT's Boolean failed: {}", f.GetMessageString()));
  }
}

OracleSsi oracle_intersect(const geom::NurbsSurface& a, const geom::NurbsSurface& b, double tol, int samples) {
  try {
    silence_occt();
    GeomInt_IntSS intersector(to_occt(a), to_occt(b), tol, true, false, false);
    if (!intersector.IsDone()) throw Error(ErrorCode::kNotConverged, "OCCT's surface intersection failed");
    OracleSsi out;
    for (int i = 1; i <= intersector.NbLines(); ++i) {
      const Handle(Geom_Curve)& c = intersector.Line(i);
      std::vector<geom::Vec3> line;
      const double t0 = c->FirstParameter(), t1 = c->LastParameter();
      for (int k = 0; k < samples; ++k) {
        const gp_Pnt p = c->Value(t0 + (t1 - t0) * k / std::max(1, samples - 1));
        line.emplace_back(p.X(), p.Y(), p.Z());
      }
      out.lines.push_back(std::move(line));
      const Handle(Geom_BSplineCurve) spline = GeomConvert::CurveToBSplineCurve(new Geom_TrimmedCurve(c, t0, t1));
      out.curves.push_back(from_occt(*spline, t0, t1));
    }
    for (int i = 1; i <= intersector.NbPoints(); ++i) {
      const gp_Pnt p = intersector.Point(i);
      out.points.emplace_back(p.X(), p.Y(), p.Z());
    }
    out.tolerance_reached = intersector.TolReached3d();
    return out;
  } catch (const Standard_Failure& f) {
    throw Error(ErrorCode::kNotConverged, fmt::format("OCCT's surface intersection failed: {}", f.GetMessageString()));
  }
}

}  // namespace brep::io
