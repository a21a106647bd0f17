#pragma once
// OCCT as the cross-check oracle, behind a header without OCCT types: what OCCT itself says
// about a file, for tests/oracle, bench/ and (later) `brep compare`.

#include <string>
#include <vector>

namespace brep::io {

struct OracleSolid {
  double volume = 0.0;  // OCCT's adaptive integration (BRepGProp, relative accuracy 1e-9)
  double area = 0.0;
  int faces = 0;
};

// One entry per solid of the file that has faces, in the order import_model lists them.
std::vector<OracleSolid> oracle_solids(const std::string& path);

}  // namespace brep::io
