#pragma once
// OCCT as the cross-check oracle, behind a header without OCCT types: what OCCT itself says
// about a file or about the engine's model converted to OCCT shapes, for tests/oracle, bench/
// and `brep compare`.

#include <string>
#include <vector>

#include "brep/csg_tree.hpp"
#include "brep/solid.hpp"
#include "geom/nurbs_surface.hpp"
#include "geom/vec.hpp"

namespace brep::io {

struct OracleSolid {
  double volume = 0.0;  // OCCT's adaptive integration (BRepGProp, relative accuracy 1e-9)
  double area = 0.0;
  int faces = 0;
};

// One entry per solid of the file that has faces, in the order import_model lists them.
std::vector<OracleSolid> oracle_solids(const std::string& path);

struct OracleCheck {
  bool valid = false;      // BRepCheck_Analyzer on the whole shape
  int free_edges = 0;      // non-degenerate edges bounding one face only (seams excepted)
  int faces = 0;
  std::vector<OracleSolid> solids;
  std::vector<std::string> problems;  // BRepCheck's complaints, one line each
  // Complaints set aside because an independent test contradicts them: BRepCheck_Solid's
  // SubshapeNotInShape where rays from the point it classified confirm the shells' nesting
  // (its one-point classification misjudges now and then).
  std::vector<std::string> overruled;
};

// The file as OCCT reads it, or the model as model_to_shape converts it.
OracleCheck oracle_check_file(const std::string& path);
OracleCheck oracle_check(const Model& model);

// BRepClass3d_SolidClassifier on the solid converted to OCCT, built once, with tolerance `tol`.
std::vector<Containment> oracle_classify(const Solid& solid, double tol, const std::vector<geom::Vec3>& points);

enum class OracleOperation { kUnion, kIntersection, kDifference };
// BRepAlgoAPI_Fuse, _Common or _Cut on the two solids converted to OCCT, imported back.
// Throws brep::Error when OCCT fails, or when it is still running after `time_limit` seconds
// (0: no limit; OCCT looks at it between its steps, through its progress indicator's break).
Model oracle_boolean(OracleOperation op, const Solid& a, const Solid& b, double tol, double time_limit = 0.0);

// GeomInt_IntSS (what GeomAPI_IntSS runs) on the two surfaces converted to OCCT B-splines at
// tolerance `tol`: each line sampled at `samples` points, and the isolated points. Throws
// brep::Error when OCCT fails.
struct OracleSsi {
  std::vector<geom::NurbsCurve3> curves;  // OCCT's lines as NURBS, on their parameter ranges
  std::vector<std::vector<geom::Vec3>> lines;
  std::vector<geom::Vec3> points;
  double tolerance_reached = 0.0;  // OCCT's own 3D estimate
};
OracleSsi oracle_intersect(const geom::NurbsSurface& a, const geom::NurbsSurface& b, double tol, int samples);

}  // namespace brep::io
