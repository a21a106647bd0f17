#include "apps/points_reader.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::cli {

std::vector<geom::Vec3> read_points(std::istream& in, const std::string& source) {
  std::vector<geom::Vec3> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double x, y, z;
    std::string extra;
    if (!(fields >> x >> y >> z) || (fields >> extra) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      throw Error(ErrorCode::kIo, fmt::format("{}:{}: expected three finite numbers \"x y z\", got \"{}\"", source,
                                              number, line));
    }
    out.emplace_back(x, y, z);
  }
  if (in.bad()) throw Error(ErrorCode::kIo, fmt::format("{}: reading failed", source));
  return out;
}

}  // namespace brep::cli
