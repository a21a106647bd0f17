#include "geom/extrusion.hpp"

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::geom {

NurbsSurface extrusion(const NurbsCurve3& profile, const Vec3& direction, int degree_v, int spans_v) {
  if (degree_v < 1 || spans_v < 1 || !(direction.norm() > 0.0) || !direction.allFinite()) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("extrusion: degree {} and {} spans across, direction of length {}", degree_v, spans_v,
                            direction.norm()));
  }
  std::vector<double> knots(static_cast<std::size_t>(degree_v) + 1, 0.0);
  for (int s = 1; s < spans_v; ++s) knots.push_back(static_cast<double>(s) / spans_v);
  knots.insert(knots.end(), static_cast<std::size_t>(degree_v) + 1, 1.0);
  const int rows = degree_v + spans_v;
  // Rows at the Greville abscissae: a B-spline reproduces v exactly with them.
  std::vector<double> greville;
  for (int j = 0; j < rows; ++j) {
    double g = 0.0;
    for (int k = 1; k <= degree_v; ++k) g += knots[static_cast<std::size_t>(j + k)];
    greville.push_back(g / degree_v);
  }
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < profile.size(); ++i) {
    for (int j = 0; j < rows; ++j) {
      points.push_back(profile.control_point(i) + greville[static_cast<std::size_t>(j)] * direction);
      weights.push_back(profile.weight(i));
    }
  }
  return NurbsSurface(profile.degree(), degree_v, profile.knots(), std::move(knots), profile.size(), rows, points,
                      profile.is_rational() ? weights : std::vector<double>{});
}

}  // namespace brep::geom
