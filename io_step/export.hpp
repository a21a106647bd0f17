#pragma once
// Writing the engine's Model as STEP (AP214 or AP242), IGES or OCCT's native BREP. Faces carry
// their NURBS surfaces and pcurves; EdgeIds shared by two patches become shared OCCT edges, so
// an exported closed solid is valid for OCCT with no free edges, without sewing. No OCCT type
// crosses this header.

#include <string>
#include <vector>

#include "brep/solid.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep::io {

enum class StepSchema { kAp214, kAp242 };

struct ExportOptions {
  StepSchema schema = StepSchema::kAp214;  // STEP only
};

// The format follows the extension: .step/.stp, .iges/.igs, .brep. The file is written under a
// temporary name and renamed, so a failure leaves no half-written file. Throws brep::Error
// naming the file, and the solid and patch where the model cannot be expressed.
void export_model(const std::string& path, const Model& model, const ExportOptions& options = {});

// 3D curves alone (a compound of edges), as STEP, IGES or BREP by the extension, coordinates
// in `length_unit`; written like export_model. Throws brep::Error naming the file.
void export_curves(const std::string& path, const std::vector<geom::NurbsCurve3>& curves,
                   const ExportOptions& options = {}, const std::string& length_unit = "mm");

// The extensions export_model writes (the same as import_model reads).
bool is_export_format(const std::string& path);

}  // namespace brep::io
