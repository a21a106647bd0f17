#pragma once
// INTERNAL to io_step/, tests/oracle and bench/: reading exchange files into OCCT shapes, and
// OCCT shapes to the engine's Model.

#include <string>

#include <TopoDS_Shape.hxx>

#include "io_step/import.hpp"

namespace brep::io {

// The file's shape as OCCT reads it (STEP, IGES or BREP by extension). Throws brep::Error.
TopoDS_Shape read_shape(const std::string& path);

Model shape_to_model(const TopoDS_Shape& shape, const std::string& source, const ImportOptions& options,
                     ImportReport* report);

}  // namespace brep::io
