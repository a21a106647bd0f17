#include <optional>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <fmt/format.h>

#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "base/replace_file.hpp"
#include "io_step/length_unit.hpp"
#include "io_step/occt_geometry.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::io {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, fmt::format("{}: {}", path, what));
}

void write_step(const std::string& path, const std::string& temporary, const TopoDS_Shape& shape, StepSchema schema,
                const LengthUnit& unit) {
  // The schema is a process-wide OCCT setting, defined once the STEP controller is: set it for
  // every write.
  STEPControl_Controller::Init();
  Interface_Static::SetCVal("write.step.schema", schema == StepSchema::kAp242 ? "AP242DIS" : "AP214IS");
  // Written in the model's own unit: OCCT scales from its session unit, made the same.
  Interface_Static::SetCVal("xstep.cascade.unit", unit.occt);
  Interface_Static::SetCVal("write.step.unit", unit.occt);
  // The file's uncertainty is the largest edge tolerance, so that readers take the model's
  // gaps as within precision instead of re-fitting its trims.
  constexpr int kGreatestTolerance = 1;
  Interface_Static::SetIVal("write.precision.mode", kGreatestTolerance);
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) fail(path, "OCCT's STEP writer refused the shape");
  if (writer.Write(temporary.c_str()) != IFSelect_RetDone) fail(path, "OCCT's STEP writer could not write the file");
}

void write_iges(const std::string& path, const std::string& temporary, const TopoDS_Shape& shape,
                const LengthUnit& unit) {
  // OCCT's IGES writer scales by a unit it caches from earlier transfers, not by its setting:
  // in a fresh process an inch model came out 25.4 times too small. Refused until that is
  // handled, rather than written wrong.
  if (std::string(unit.label) != "mm") {
    fail(path, fmt::format("IGES export in '{}' is not supported yet (millimetres only); write STEP, which keeps "
                           "the unit", unit.label));
  }
  IGESControl_Controller::Init();
  Interface_Static::SetCVal("xstep.cascade.unit", unit.occt);
  IGESControl_Writer writer(unit.occt, 1);  // mode 1: faces as trimmed surfaces with B-rep topology (MSBO)
  if (!writer.AddShape(shape)) fail(path, "OCCT's IGES writer refused the shape");
  writer.ComputeModel();
  if (!writer.Write(temporary.c_str())) fail(path, "OCCT's IGES writer could not write the file");
}

}  // namespace

bool is_export_format(const std::string& path) { return is_exchange_format(path); }

void write_shape(const std::string& path, const TopoDS_Shape& shape, StepSchema schema, const std::string& length_unit) {
  const std::string e = lowercase_extension(path);
  if (!is_export_format(path)) fail(path, fmt::format("'{}' is not a STEP, IGES or BREP extension", e));
  const std::optional<LengthUnit> unit = unit_by_label(length_unit);
  if (!unit) fail(path, fmt::format("the length unit '{}' is not one STEP and IGES know ({})", length_unit, unit_labels()));
  silence_occt();
  replace_file(path, [&](const std::string& temporary) {
    try {
      if (e == ".step" || e == ".stp") {
        write_step(path, temporary, shape, schema, *unit);
      } else if (e == ".iges" || e == ".igs") {
        write_iges(path, temporary, shape, *unit);
      } else if (!BRepTools::Write(shape, temporary.c_str())) {
        fail(path, "OCCT could not write the BREP file");
      }
    } catch (const Standard_Failure& f) {
      fail(path, fmt::format("OCCT failed writing it: {}", f.GetMessageString()));
    }
  });
}

void export_model(const std::string& path, const Model& model, const ExportOptions& options) {
  if (!is_export_format(path)) fail(path, fmt::format("'{}' is not a STEP, IGES or BREP extension", lowercase_extension(path)));
  if (model.solids.empty() && model.open_shells.empty()) fail(path, "the model is empty: nothing to write");
  TopoDS_Shape shape;
  try {
    shape = model_to_shape(model);
  } catch (const Error& e) {
    throw Error(e.code(), fmt::format("{}: {}", path, e.what()));
  }
  write_shape(path, shape, options.schema, model.length_unit);
}

void export_curves(const std::string& path, const std::vector<geom::NurbsCurve3>& curves, const ExportOptions& options,
                   const std::string& length_unit) {
  if (!is_export_format(path)) fail(path, fmt::format("'{}' is not a STEP, IGES or BREP extension", lowercase_extension(path)));
  if (curves.empty()) fail(path, "no curves: nothing to write");
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  try {
    for (std::size_t i = 0; i < curves.size(); ++i) {
      BRepBuilderAPI_MakeEdge edge(to_occt(curves[i]));
      if (!edge.IsDone()) fail(path, fmt::format("curve {} cannot be made an OCCT edge", i));
      builder.Add(compound, edge.Edge());
    }
  } catch (const Standard_Failure& f) {
    fail(path, fmt::format("OCCT refused a curve: {}", f.GetMessageString()));
  }
  write_shape(path, compound, options.schema, length_unit);
}

}  // namespace brep::io
