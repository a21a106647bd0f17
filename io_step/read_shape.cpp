#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <type_traits>

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_Static.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <XSControl_Reader.hxx>
#include <XSControl_WorkSession.hxx>
#include <fmt/format.h>

#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "io_step/iges_records.hpp"
#include "io_step/length_unit.hpp"
#include "io_step/step_syntax.hpp"
#include "io_step/occt_shape.hpp"

namespace brep::io {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kIo, fmt::format("{}: {}", path, what));
}

// The engine's trims are the pcurves: where a file has them, the readers keep them rather than
// re-projecting the 3D curves (a process-wide OCCT setting, set before every read).
void prefer_pcurves() {
  constexpr int k2dPreferred = 2;
  Interface_Static::SetIVal("read.surfacecurve.mode", k2dPreferred);
}

void check_readable(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot read: " + ec.message());
  if (size == 0) fail(path, "the file is empty");
}

// The file's length unit, by the name the file gives it; millimetres when it names none or
// one the engine does not know (OCCT then converts to millimetres).
LengthUnit file_unit(STEPControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  if (lengths.IsEmpty()) return *unit_by_label("mm");
  return unit_by_file_name(lengths.First().ToCString()).value_or(*unit_by_label("mm"));
}

LengthUnit file_unit(IGESControl_Reader& reader) {
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (model.IsNull()) return *unit_by_label("mm");
  const Handle(TCollection_HAsciiString) name = model->GlobalSection().UnitName();
  if (name.IsNull()) return *unit_by_label("mm");
  return unit_by_file_name(name->ToCString()).value_or(*unit_by_label("mm"));
}

// Entities the reader could not load (dangling or mistyped references, bad parameters) would
// reach the translator as null handles, and OCCT's translator dereferences them (found by
// fuzz/step_import_fuzz: a segfault, which no exception handler catches): refuse the file first,
// naming the entity.
void refuse_load_failures(XSControl_Reader& reader, const std::string& path, const char* format) {
  const Interface_CheckIterator checks = reader.WS()->ModelCheckList();
  for (checks.Start(); checks.More(); checks.Next()) {
    const Handle(Interface_Check)& check = checks.Value();
    if (check.IsNull() || !check->HasFailed()) continue;
    const Handle(TCollection_HAsciiString) message = check->Fail(1);
    const std::string why = message.IsNull() ? std::string("no reason given") : std::string(message->ToCString());
    // OCCT's placeholder when it kept no check data for the model: not a failure of the file.
    if (why == "DATA NOT AVAILABLE FOR CHECK") continue;
    if (checks.Number() == 0) fail(path, fmt::format("the {} file cannot be read: {}", format, why));
    fail(path, fmt::format("{} entity #{} cannot be read: {}", format, checks.Number(), why));
  }
}

template <class Reader>
TopoDS_Shape read_with(Reader& reader, const std::string& path, const char* format, std::string* length_unit) {
  const IFSelect_ReturnStatus status = reader.ReadFile(path.c_str());
  if (status != IFSelect_RetDone) {
    fail(path, fmt::format("not a readable {} file (the {} reader gave up: status {})", format, format,
                           static_cast<int>(status)));
  }
  refuse_load_failures(reader, path, format);
  // Coordinates stay in the file's unit: OCCT scales from it to its session unit, made the same.
  // The IGES reader takes the session unit when it reads the file: read again if it changes.
  const LengthUnit unit = file_unit(reader);
  const char* session = Interface_Static::CVal("xstep.cascade.unit");
  const bool changed = session == nullptr || std::string(session) != unit.occt;
  Interface_Static::SetCVal("xstep.cascade.unit", unit.occt);
  if (changed && std::is_same_v<Reader, IGESControl_Reader> && reader.ReadFile(path.c_str()) != IFSelect_RetDone) {
    fail(path, fmt::format("not a readable {} file", format));
  }
  if (length_unit) *length_unit = unit.label;
  if (reader.TransferRoots() == 0) fail(path, fmt::format("the {} file holds no shape OCCT can translate", format));
  TopoDS_Shape shape = reader.OneShape();
  if (shape.IsNull()) fail(path, fmt::format("the {} file holds no shape", format));
  return shape;
}

}  // namespace

void silence_occt() {
  static const bool done = [] {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

bool is_exchange_format(const std::string& path) {
  const std::string e = lowercase_extension(path);
  return e == ".step" || e == ".stp" || e == ".iges" || e == ".igs" || e == ".brep";
}

void check_exchange_file(const std::string& path) {
  const std::string e = lowercase_extension(path);
  if (!is_exchange_format(path)) fail(path, fmt::format("'{}' is not a STEP, IGES or BREP extension", e));
  check_readable(path);
  const bool step = e == ".step" || e == ".stp", iges = e == ".iges" || e == ".igs";
  if (!step && !iges) return;
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (step) require_step_syntax(path, text);
  if (iges) require_iges_records(path, text);
}

TopoDS_Shape read_checked_shape(const std::string& path, std::string* length_unit) {
  if (length_unit) *length_unit = "mm";
  const std::string e = lowercase_extension(path);
  silence_occt();
  try {
    if (e == ".step" || e == ".stp") {
      STEPControl_Controller::Init();
      prefer_pcurves();
      STEPControl_Reader reader;
      return read_with(reader, path, "STEP", length_unit);
    }
    if (e == ".iges" || e == ".igs") {
      IGESControl_Controller::Init();
      prefer_pcurves();
      IGESControl_Reader reader;
      return read_with(reader, path, "IGES", length_unit);
    }
    TopoDS_Shape shape;
    BRep_Builder builder;
    if (!BRepTools::Read(shape, path.c_str(), builder) || shape.IsNull()) fail(path, "not a readable BREP file");
    return shape;
  } catch (const Standard_Failure& f) {
    fail(path, fmt::format("OCCT failed reading it: {}", f.GetMessageString()));
  }
}

TopoDS_Shape read_shape(const std::string& path, std::string* length_unit) {
  check_exchange_file(path);
  return read_checked_shape(path, length_unit);
}

Model import_model(const std::string& path, const ImportOptions& options, ImportReport* report) {
  std::string unit;
  // Files from other systems are read in a child process. OCCT's own BREP files, which its own
  // tools write, in this one: passing a shape back costs about what reading it does (Top.brep:
  // read 22 ms, written for the parent 8 to 15, read back 15 to 22).
  const bool isolated = lowercase_extension(path) != ".brep";
  const TopoDS_Shape shape = isolated ? read_shape_isolated(path, &unit, options.time_limit) : read_shape(path, &unit);
  Model m = shape_to_model(shape, path, options, report);
  m.length_unit = unit;
  return m;
}

}  // namespace brep::io
