#include "tests/oracle/occt_primitives.hpp"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <fmt/format.h>

#include "base/error.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::test {

namespace {

gp_Ax2 frame(const Placement& at) {
  return gp_Ax2(gp_Pnt(at.origin.x(), at.origin.y(), at.origin.z()), gp_Dir(at.axis.x(), at.axis.y(), at.axis.z()),
                gp_Dir(at.ref_direction.x(), at.ref_direction.y(), at.ref_direction.z()));
}

}  // namespace

TopoDS_Shape occt_primitive(const stress::ShapeSpec& spec) {
  const geom::Vec3& p = spec.size;
  const gp_Ax2 ax = frame(spec.at);
  switch (spec.kind) {
    case stress::ShapeKind::kBox: return BRepPrimAPI_MakeBox(ax, p.x(), p.y(), p.z()).Shape();
    case stress::ShapeKind::kSphere: return BRepPrimAPI_MakeSphere(ax, p.x()).Shape();
    case stress::ShapeKind::kCylinder: return BRepPrimAPI_MakeCylinder(ax, p.x(), p.y()).Shape();
    case stress::ShapeKind::kCone: return BRepPrimAPI_MakeCone(ax, p.x(), p.y(), p.z()).Shape();
    case stress::ShapeKind::kTorus: return BRepPrimAPI_MakeTorus(ax, p.x(), p.y()).Shape();
    case stress::ShapeKind::kBlob: break;
  }
  return io::solid_to_shape(stress::make_solid(spec), 1e-7, 0, true);
}

double occt_boolean_volume(boolean::Operation op, const TopoDS_Shape& a, const TopoDS_Shape& b) {
  try {
    TopoDS_Shape result;
    const auto run = [&](BRepAlgoAPI_BooleanOperation&& algo) {
      if (!algo.IsDone() || algo.HasErrors()) throw Error(ErrorCode::kNotConverged, "OCCT's Boolean failed");
      result = algo.Shape();
    };
    switch (op) {
      case boolean::Operation::kUnion: run(BRepAlgoAPI_Fuse(a, b)); break;
      case boolean::Operation::kIntersection: run(BRepAlgoAPI_Common(a, b)); break;
      case boolean::Operation::kDifference: run(BRepAlgoAPI_Cut(a, b)); break;
    }
    GProp_GProps props;
    BRepGProp::VolumeProperties(result, props, 1e-10);
    return props.Mass();
  } catch (const Standard_Failure& f) {
    throw Error(ErrorCode::kNotConverged, fmt::format("OCCT's Boolean failed: {}", f.GetMessageString()));
  }
}

}  // namespace brep::test
