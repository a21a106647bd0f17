#include "apps/loops_reader.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::cli {

namespace {

std::vector<double> read_numbers(std::istringstream& fields, const std::string& where) {
  std::vector<double> numbers;
  for (double x = 0.0; fields >> x;) {
    if (!std::isfinite(x)) throw Error(ErrorCode::kIo, fmt::format("{}: a coordinate is not finite", where));
    numbers.push_back(x);
  }
  if (!fields.eof()) throw Error(ErrorCode::kIo, fmt::format("{}: expected numbers", where));
  return numbers;
}

std::vector<geom::Vec2> as_points(const std::vector<double>& numbers, const std::string& where) {
  if (numbers.size() % 2 != 0) {
    throw Error(ErrorCode::kIo, fmt::format("{}: {} numbers do not make \"u v\" pairs", where, numbers.size()));
  }
  std::vector<geom::Vec2> points;
  for (std::size_t k = 0; k < numbers.size(); k += 2) points.emplace_back(numbers[k], numbers[k + 1]);
  return points;
}

}  // namespace

std::vector<DrawnCurve> read_loops(std::istream& in, const std::string& source) {
  std::vector<DrawnCurve> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = fmt::format("{}:{}", source, number);
    std::istringstream fields(line);
    std::string role, kind;
    fields >> role >> kind;
    if (role != "island" && role != "lake") {
      throw Error(ErrorCode::kIo, fmt::format("{}: expected 'island' or 'lake', got '{}'", where, role));
    }
    const TrimRole r = role == "island" ? TrimRole::kIsland : TrimRole::kLake;
    try {
      const std::vector<double> numbers = read_numbers(fields, where);
      if (kind == "polygon") {
        out.push_back({{closed_polygon(as_points(numbers, where)), r}, where});
      } else if (kind == "spline") {
        out.push_back({{closed_spline(as_points(numbers, where)), r}, where});
      } else if (kind == "circle") {
        if (numbers.size() != 3) throw Error(ErrorCode::kIo, fmt::format("{}: expected 'circle u v r'", where));
        out.push_back({{circle_curve(geom::Vec2(numbers[0], numbers[1]), numbers[2]), r}, where});
      } else {
        throw Error(ErrorCode::kIo, fmt::format("{}: unknown curve '{}' (polygon, spline or circle)", where, kind));
      }
    } catch (const Error& e) {
      const std::string what = e.what();
      throw Error(e.code(), what.rfind(where, 0) == 0 ? what : fmt::format("{}: {}", where, what));
    }
  }
  if (in.bad()) throw Error(ErrorCode::kIo, fmt::format("{}: reading failed", source));
  if (out.empty()) throw Error(ErrorCode::kIo, fmt::format("{}: no curves", source));
  return out;
}

}  // namespace brep::cli
