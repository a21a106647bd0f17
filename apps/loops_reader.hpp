#pragma once
// The loops files of `brep trim`: one closed curve per line, drawn in a surface's domain:
//   island|lake polygon u1 v1 u2 v2 ...   island|lake spline u1 v1 ...   island|lake circle u v r
// Blank lines and lines starting with '#' are skipped.

#include <istream>
#include <string>
#include <vector>

#include "brep/user_trimming.hpp"

namespace brep::cli {

struct DrawnCurve {
  UserTrimCurve curve;
  std::string where;  // file:line, for errors about the curve
};

// Throws brep::Error naming source:line for a line that is not a curve (or the file when it
// has none).
std::vector<DrawnCurve> read_loops(std::istream& in, const std::string& source);

}  // namespace brep::cli
