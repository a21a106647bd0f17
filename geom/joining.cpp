#include "geom/joining.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/degree_elevation.hpp"
#include "geom/reparametrization.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

template <int Dim>
NurbsCurve<Dim> join(std::span<const NurbsCurve<Dim>> pieces, double tolerance) {
  using HPoint = typename NurbsCurve<Dim>::HPoint;
  if (pieces.empty()) throw Error(ErrorCode::kInvalidArgument, "join: no curves");
  int degree = 0;
  for (const NurbsCurve<Dim>& c : pieces) degree = std::max(degree, c.degree());
  std::vector<double> knots;
  std::vector<HPoint> points;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const NurbsCurve<Dim> c = pieces[k].degree() < degree ? elevate_degree(pieces[k], degree - pieces[k].degree())
                                                          : pieces[k];
    std::vector<HPoint> h = c.homogeneous_points();
    if (k == 0) {
      knots = c.knots();
      points = std::move(h);
      continue;
    }
    const double gap_param = std::abs(c.first_param() - knots.back());
    const double gap_point = (c.evaluate(c.first_param()) - pieces[k - 1].evaluate(pieces[k - 1].last_param())).norm();
    if (gap_param > 1e-12 * (1.0 + std::abs(knots.back())) || gap_point > tolerance) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("join: curve {} starts {:.3g} away from where curve {} ends (parameter gap {:.3g})", k,
                              gap_point, k - 1, gap_param));
    }
    const double scale = points.back()[Dim] / h.front()[Dim];
    for (HPoint& p : h) p *= scale;
    // The clamped end knots (degree + 1 each) become one knot of multiplicity degree.
    knots.pop_back();
    knots.insert(knots.end(), c.knots().begin() + degree + 1, c.knots().end());
    points.insert(points.end(), h.begin() + 1, h.end());
  }
  return NurbsCurve<Dim>::from_homogeneous(degree, std::move(knots), std::move(points));
}

template <int Dim>
NurbsCurve<Dim> rotated(const NurbsCurve<Dim>& c, double t) {
  const double a = c.first_param(), b = c.last_param();
  const double eps = 1e-12 * (b - a);
  if (t <= a + eps || t >= b - eps) return c;
  const std::vector<NurbsCurve<Dim>> halves{segment(c, t, b), reparametrized(segment(c, a, t), b, b + (t - a))};
  const double gap = (c.evaluate(a) - c.evaluate(b)).norm();
  return join<Dim>(halves, 1e-9 * (1.0 + c.evaluate(a).norm()) + gap);
}

template NurbsCurve<2> rotated<2>(const NurbsCurve<2>&, double);
template NurbsCurve<3> rotated<3>(const NurbsCurve<3>&, double);
template NurbsCurve<2> join<2>(std::span<const NurbsCurve<2>>, double);
template NurbsCurve<3> join<3>(std::span<const NurbsCurve<3>>, double);

}  // namespace brep::geom
