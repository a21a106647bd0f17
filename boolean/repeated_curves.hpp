#pragma once
// Curves found twice: an edge traced by SSI from two seeds, or cut from one patch by two
// patches of the other solid that meet along it (a cone's base circle on a cylinder's wall,
// from the cone's cap and from its side). The longer curves are kept; a curve whose samples
// all lie within `reach` of kept ones is a repeat.

#include <algorithm>
#include <numeric>
#include <vector>

#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep::boolean {

// Points sampled along a curve to tell whether others already cover it.
inline constexpr int kRepeatSamples = 8;

// The indices of the curves to keep, in their original order.
template <int Dim>
std::vector<std::size_t> distinct_curves(const std::vector<const geom::NurbsCurve<Dim>*>& curves, double reach) {
  std::vector<std::size_t> order(curves.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Longest first by the length of the control polygon (parameters differ between curves).
  std::vector<double> length(curves.size(), 0.0);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& p = curves[i]->control_points();
    for (std::size_t k = 1; k < p.size(); ++k) length[i] += (p[k] - p[k - 1]).norm();
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  // A curve's control box holds it: points outside the box by more than the reach are not
  // near it, without the projection.
  std::vector<geom::Box<Dim>> boxes;
  for (const auto* c : curves) boxes.push_back(geom::control_box(*c));
  std::vector<std::size_t> kept;
  for (const std::size_t i : order) {
    const geom::NurbsCurve<Dim>& c = *curves[i];
    bool covered = !kept.empty();
    for (int k = 0; k <= kRepeatSamples && covered; ++k) {
      const double t = c.first_param() + (c.last_param() - c.first_param()) * k / kRepeatSamples;
      const auto p = c.evaluate(t);
      covered = std::any_of(kept.begin(), kept.end(), [&](std::size_t j) {
        return boxes[j].contains(p, reach) && geom::closest_point(*curves[j], p).distance <= reach;
      });
    }
    if (!covered) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace brep::boolean
