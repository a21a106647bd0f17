#pragma once
// The points files of `brep classify`: one "x y z" per line; blank lines and lines starting
// with '#' skipped.

#include <istream>
#include <string>
#include <vector>

#include "geom/vec.hpp"

namespace brep::cli {

// Throws brep::Error naming source:line for a line that is not three finite numbers.
std::vector<geom::Vec3> read_points(std::istream& in, const std::string& source);

}  // namespace brep::cli
