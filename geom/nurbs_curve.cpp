#include "geom/nurbs_curve.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/rational.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom {

template <int Dim>
NurbsCurve<Dim>::NurbsCurve(int degree, std::vector<double> knots, std::vector<Point> points,
                            std::vector<double> weights)
    : degree_(degree), knots_(std::move(knots)) {
  if (!weights.empty() && weights.size() != points.size()) {
    throw Error(ErrorCode::kInvalidControlPoints,
                fmt::format("NURBS curve: {} weights for {} control points", weights.size(), points.size()));
  }
  points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw Error(ErrorCode::kInvalidWeights,
                  fmt::format("NURBS curve: weight {} of control point {} is not finite and positive", w, i));
    }
    points_[i].template head<Dim>() = w * points[i];
    points_[i][Dim] = w;
  }
  validate();
}

template <int Dim>
NurbsCurve<Dim> NurbsCurve<Dim>::from_homogeneous(int degree, std::vector<double> knots,
                                                  std::vector<HPoint> points) {
  NurbsCurve c;
  c.degree_ = degree;
  c.knots_ = std::move(knots);
  c.points_ = std::move(points);
  for (std::size_t i = 0; i < c.points_.size(); ++i) {
    const double w = c.points_[i][Dim];
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw Error(ErrorCode::kInvalidWeights,
                  fmt::format("NURBS curve: weight {} of control point {} is not finite and positive", w, i));
    }
  }
  c.validate();
  return c;
}

template <int Dim>
void NurbsCurve<Dim>::validate() {
  if (points_.empty()) throw Error(ErrorCode::kInvalidControlPoints, "NURBS curve: no control points");
  validate_knots(knots_, degree_, points_.size(), true, "NURBS curve");
  rational_ = false;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw Error(ErrorCode::kInvalidControlPoints,
                  fmt::format("NURBS curve: control point {} has a non-finite coordinate", i));
    }
    if (points_[i][Dim] != 1.0) rational_ = true;
  }
}

template <int Dim>
typename NurbsCurve<Dim>::Point NurbsCurve<Dim>::control_point(int i) const {
  const HPoint& h = points_[static_cast<std::size_t>(i)];
  return h.template head<Dim>() / h[Dim];
}

template <int Dim>
std::vector<typename NurbsCurve<Dim>::Point> NurbsCurve<Dim>::control_points() const {
  std::vector<Point> out;
  out.reserve(points_.size());
  for (int i = 0; i < size(); ++i) out.push_back(control_point(i));
  return out;
}

template <int Dim>
std::vector<double> NurbsCurve<Dim>::weights() const {
  std::vector<double> out;
  out.reserve(points_.size());
  for (const HPoint& h : points_) out.push_back(h[Dim]);
  return out;
}

template <int Dim>
typename NurbsCurve<Dim>::Point NurbsCurve<Dim>::evaluate(double u) const {
  double basis[kMaxDegree + 1];
  const int span = find_span(knots_, degree_, u);
  basis_functions(knots_, span, degree_, u, basis);
  HPoint h = HPoint::Zero();
  const HPoint* p = points_.data() + (span - degree_);
  for (int j = 0; j <= degree_; ++j) h += basis[j] * p[j];
  return h.template head<Dim>() / h[Dim];
}

template <int Dim>
void NurbsCurve<Dim>::derivatives(double u, int order, Point* out) const {
  // Stack scratch for the orders anyone asks for in practice; heap beyond.
  constexpr int kStackOrder = 8;
  double stack_ders[(kStackOrder + 1) * (kMaxDegree + 1)];
  HPoint stack_aw[kStackOrder + 1];
  std::vector<double> heap_ders;
  std::vector<HPoint> heap_aw;
  double* ders = stack_ders;
  HPoint* aw = stack_aw;
  if (order > kStackOrder) {
    heap_ders.resize(static_cast<std::size_t>((order + 1) * (degree_ + 1)));
    heap_aw.resize(static_cast<std::size_t>(order + 1));
    ders = heap_ders.data();
    aw = heap_aw.data();
  }
  const int span = find_span(knots_, degree_, u);
  basis_derivatives(knots_, span, degree_, u, order, ders);
  const HPoint* p = points_.data() + (span - degree_);
  for (int k = 0; k <= order; ++k) {
    aw[k].setZero();
    for (int j = 0; j <= degree_; ++j) aw[k] += ders[k * (degree_ + 1) + j] * p[j];
  }
  if (!rational_) {
    // Every weight is 1: the homogeneous derivatives are the derivatives.
    for (int k = 0; k <= order; ++k) out[k] = aw[k].template head<Dim>();
    return;
  }
  detail::rational_curve_derivatives(aw, Dim, order, out);
}

template <int Dim>
typename NurbsCurve<Dim>::Point NurbsCurve<Dim>::derivative(double u, int k) const {
  std::vector<Point> d(static_cast<std::size_t>(k + 1));
  derivatives(u, k, d.data());
  return d.back();
}

template <int Dim>
typename NurbsCurve<Dim>::Point NurbsCurve<Dim>::tangent(double u) const {
  Point d[2];
  derivatives(u, 1, d);
  const double len = d[1].norm();
  return len > 0.0 ? Point(d[1] / len) : Point(Point::Zero());
}

template class NurbsCurve<2>;
template class NurbsCurve<3>;

}  // namespace brep::geom
