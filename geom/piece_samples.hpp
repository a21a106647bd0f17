#pragma once
// A curve's points and first derivatives at the same local parameters of each of its Bezier
// pieces (knot spans), with the Bernstein weights of those parameters computed once: for work
// that samples every piece alike (fitting to a face, measuring a connection along a curve),
// each sample costs a weighted sum of degree + 1 control points, with no knot search, basis
// recursion or de Casteljau triangle.

#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

template <int Dim>
class PieceSamples {
 public:
  using Point = typename NurbsCurve<Dim>::Point;

  // `local`: the parameters in [0, 1] of a piece's span at which every piece is sampled.
  PieceSamples(const NurbsCurve<Dim>& curve, const std::vector<double>& local);

  int pieces() const { return static_cast<int>(spans_.size()); }
  // The span of piece `i` in the curve's parameter.
  double first(int i) const { return spans_[static_cast<std::size_t>(i)].first; }
  double last(int i) const { return spans_[static_cast<std::size_t>(i)].second; }
  // The point and the first derivative (in the curve's parameter) at sample `k` of piece `i`.
  Point point(int i, int k) const;
  Point derivative(int i, int k) const;

 private:
  using HPoint = typename NurbsCurve<Dim>::HPoint;
  int degree_ = 0;
  std::vector<double> weights_, slopes_;  // per sample, the degree + 1 Bernstein values and d/ds
  std::vector<HPoint> points_;            // per piece, degree + 1 homogeneous control points
  std::vector<std::pair<double, double>> spans_;
  HPoint sum(const std::vector<double>& w, int i, int k) const;
};

extern template class PieceSamples<2>;
extern template class PieceSamples<3>;

}  // namespace brep::geom
