#include "geom/piece_samples.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

namespace {

// The Bernstein polynomials of degree p at s and their derivatives.
void bernstein(int p, double s, double* value, double* slope) {
  std::vector<double> lower(static_cast<std::size_t>(p) + 1, 0.0);  // degree p - 1
  lower[0] = 1.0;
  for (int d = 1; d < p; ++d) {
    for (int i = d; i >= 0; --i) lower[static_cast<std::size_t>(i)] = (1 - s) * lower[static_cast<std::size_t>(i)] + (i > 0 ? s * lower[static_cast<std::size_t>(i) - 1] : 0.0);
  }
  for (int i = 0; i <= p; ++i) {
    const double below = i > 0 ? lower[static_cast<std::size_t>(i) - 1] : 0.0;
    const double here = i < p ? lower[static_cast<std::size_t>(i)] : 0.0;
    value[i] = p == 0 ? 1.0 : (1 - s) * here + s * below;
    slope[i] = p * (below - here);
  }
}

}  // namespace

template <int Dim>
PieceSamples<Dim>::PieceSamples(const NurbsCurve<Dim>& curve, std::vector<double> local)
    : degree_(curve.degree()), local_(std::move(local)) {
  for (double s : local_) {
    if (!(s >= 0.0 && s <= 1.0)) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("piece samples: local parameter {} outside [0, 1]", s));
    }
  }
  const std::size_t n = static_cast<std::size_t>(degree_) + 1;
  weights_.resize(local_.size() * n);
  slopes_.resize(local_.size() * n);
  for (std::size_t k = 0; k < local_.size(); ++k) bernstein(degree_, local_[k], &weights_[k * n], &slopes_[k * n]);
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
  if (n == 4) return b[0] * p[0] + b[1] * p[1] + b[2] * p[2] + b[3] * p[3];  // cubics, unrolled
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
