#include "geom/piece_samples.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

template <int Dim>
PieceSamples<Dim>::PieceSamples(const NurbsCurve<Dim>& curve, const std::vector<double>& local) : degree_(curve.degree()) {
  const std::size_t n = static_cast<std::size_t>(degree_) + 1;
  // The Bernstein polynomials are the B-spline basis on the Bezier knots 0^(p+1) 1^(p+1).
  std::vector<double> bezier_knots(n, 0.0);
  bezier_knots.resize(2 * n, 1.0);
  std::vector<double> values(2 * n);  // the basis and its derivative
  weights_.resize(local.size() * n);
  slopes_.resize(local.size() * n);
  for (std::size_t k = 0; k < local.size(); ++k) {
    if (!(local[k] >= 0.0 && local[k] <= 1.0)) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("piece samples: local parameter {} outside [0, 1]", local[k]));
    }
    basis_derivatives(bezier_knots, degree_, degree_, local[k], 1, values.data());
    std::copy(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n), weights_.begin() + static_cast<std::ptrdiff_t>(k * n));
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(n), values.end(), slopes_.begin() + static_cast<std::ptrdiff_t>(k * n));
  }
  for (const BezierPolygon<Dim>& piece : bezier_polygons(curve)) {
    points_.insert(points_.end(), piece.points.begin(), piece.points.end());
    spans_.emplace_back(piece.first, piece.last);
  }
}

template <int Dim>
typename PieceSamples<Dim>::HPoint PieceSamples<Dim>::sum(const std::vector<double>& w, int i, int k) const {
  const std::size_t n = static_cast<std::size_t>(degree_) + 1;
  const HPoint* p = &points_[static_cast<std::size_t>(i) * n];
  const double* b = &w[static_cast<std::size_t>(k) * n];
  // Cubics, nearly every curve sampled, unrolled: the loop costs them half again.
  if (n == 4) return b[0] * p[0] + b[1] * p[1] + b[2] * p[2] + b[3] * p[3];
  HPoint h = HPoint::Zero();
  for (std::size_t j = 0; j < n; ++j) h += b[j] * p[j];
  return h;
}

template <int Dim>
typename PieceSamples<Dim>::Point PieceSamples<Dim>::point(int i, int k) const {
  const HPoint h = sum(weights_, i, k);
  return h.template head<Dim>() / h[Dim];
}

template <int Dim>
typename PieceSamples<Dim>::Point PieceSamples<Dim>::derivative(int i, int k) const {
  // The quotient rule on the homogeneous point, then d/ds to d/dt.
  const HPoint h = sum(weights_, i, k), dh = sum(slopes_, i, k);
  const Point c = h.template head<Dim>() / h[Dim];
  return (dh.template head<Dim>() - dh[Dim] * c) / (h[Dim] * (last(i) - first(i)));
}

template class PieceSamples<2>;
template class PieceSamples<3>;

}  // namespace brep::geom
