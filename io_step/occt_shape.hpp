#pragma once
// INTERNAL to io_step/, tests/oracle and bench/: reading exchange files into OCCT shapes, OCCT
// shapes to the engine's Model, and back.

#include <string>

#include <TopoDS_Shape.hxx>

#include "io_step/export.hpp"
#include "io_step/import.hpp"

namespace brep::io {

// OCCT's readers and writers print traces and errors on standard output; the engine reports
// failures itself, once, as a brep::Error. Called before every read and write.
void silence_occt();

// The file's shape as OCCT reads it (STEP, IGES or BREP by extension), in the file's own
// length unit (its label in `length_unit`; BREP files: "mm"). Throws brep::Error.
TopoDS_Shape read_shape(const std::string& path, std::string* length_unit = nullptr);

// read_shape's two halves: the engine's own checks of the file (its extension, that it can be
// read, and before OCCT parses it a STEP file's syntax, an IGES file's records), then OCCT's read
// of a file that passed them.
void check_exchange_file(const std::string& path);
TopoDS_Shape read_checked_shape(const std::string& path, std::string* length_unit = nullptr);

// read_shape with the checks in this process and OCCT's read in a child process
// (io_step/isolated_read.cpp): a crash of OCCT's reader on a malformed file is a brep::Error
// naming the file, not the caller's death, and so is a read that outlasts `time_limit` seconds
// (0: ImportOptions' default). What import_model uses for STEP and IGES files.
TopoDS_Shape read_shape_isolated(const std::string& path, std::string* length_unit = nullptr, double time_limit = 0.0);

Model shape_to_model(const TopoDS_Shape& shape, const std::string& source, const ImportOptions& options,
                     ImportReport* report);

// A solid (closed: a TopoDS_Solid) or an open shell (a TopoDS_Shell) built from the model's
// own topology; `tol` is the tolerance given to its edges and vertices (raised where the
// geometry needs it). `solid_number` names it in errors.
TopoDS_Shape solid_to_shape(const Solid& solid, double tol, int solid_number, bool closed);
// A compound of the model's solids, then its open shells.
TopoDS_Shape model_to_shape(const Model& model);

// Writes the shape by the path's extension (STEP, IGES, BREP), through a temporary file, its
// coordinates in `length_unit` (a Model::length_unit label).
void write_shape(const std::string& path, const TopoDS_Shape& shape, StepSchema schema,
                 const std::string& length_unit = "mm");

}  // namespace brep::io
