#include "geom/nurbs_surface.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/basis.hpp"
#include "geom/detail/rational.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom {

NurbsSurface::NurbsSurface(int degree_u, int degree_v, std::vector<double> knots_u,
                           std::vector<double> knots_v, int count_u, int count_v,
                           const std::vector<Vec3>& points, const std::vector<double>& weights)
    : degree_u_(degree_u),
      degree_v_(degree_v),
      count_u_(count_u),
      count_v_(count_v),
      knots_u_(std::move(knots_u)),
      knots_v_(std::move(knots_v)) {
  if (count_u <= 0 || count_v <= 0 ||
      points.size() != static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v)) {
    throw Error(ErrorCode::kInvalidControlPoints,
                fmt::format("NURBS surface: {} control points for a {} x {} net", points.size(), count_u, count_v));
  }
  if (!weights.empty() && weights.size() != points.size()) {
    throw Error(ErrorCode::kInvalidControlPoints,
                fmt::format("NURBS surface: {} weights for {} control points", weights.size(), points.size()));
  }
  points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw Error(ErrorCode::kInvalidWeights,
                  fmt::format("NURBS surface: weight {} of control point ({}, {}) is not finite and positive", w,
                              i / static_cast<std::size_t>(count_v), i % static_cast<std::size_t>(count_v)));
    }
    points_[i] = Vec4(w * points[i].x(), w * points[i].y(), w * points[i].z(), w);
  }
  validate();
}

NurbsSurface NurbsSurface::from_homogeneous(int degree_u, int degree_v, std::vector<double> knots_u,
                                            std::vector<double> knots_v, int count_u, int count_v,
                                            std::vector<Vec4> points) {
  NurbsSurface s;
  s.degree_u_ = degree_u;
  s.degree_v_ = degree_v;
  s.count_u_ = count_u;
  s.count_v_ = count_v;
  s.knots_u_ = std::move(knots_u);
  s.knots_v_ = std::move(knots_v);
  s.points_ = std::move(points);
  if (count_u <= 0 || count_v <= 0 ||
      s.points_.size() != static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v)) {
    throw Error(ErrorCode::kInvalidControlPoints,
                fmt::format("NURBS surface: {} control points for a {} x {} net", s.points_.size(), count_u, count_v));
  }
  for (std::size_t i = 0; i < s.points_.size(); ++i) {
    const double w = s.points_[i][3];
    if (!std::isfinite(w) || !(w > 0.0)) {
      throw Error(ErrorCode::kInvalidWeights,
                  fmt::format("NURBS surface: weight {} of control point ({}, {}) is not finite and positive", w,
                              i / static_cast<std::size_t>(count_v), i % static_cast<std::size_t>(count_v)));
    }
  }
  s.validate();
  return s;
}

void NurbsSurface::validate() {
  validate_knots(knots_u_, degree_u_, static_cast<std::size_t>(count_u_), true, "NURBS surface, u direction");
  validate_knots(knots_v_, degree_v_, static_cast<std::size_t>(count_v_), true, "NURBS surface, v direction");
  rational_ = false;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw Error(ErrorCode::kInvalidControlPoints,
                  fmt::format("NURBS surface: control point ({}, {}) has a non-finite coordinate",
                              i / static_cast<std::size_t>(count_v_), i % static_cast<std::size_t>(count_v_)));
    }
    if (points_[i][3] != 1.0) rational_ = true;
  }
  reciprocals_u_ = detail::reciprocal_knot_differences(knots_u_, degree_u_);
  reciprocals_v_ = detail::reciprocal_knot_differences(knots_v_, degree_v_);
}

Vec3 NurbsSurface::control_point(int i, int j) const {
  const Vec4& h = homogeneous_point(i, j);
  return h.head<3>() / h[3];
}

namespace {

struct NetView {
  const double* knots_u;
  const double* knots_v;
  int degree_u, degree_v, count_v;
  const Vec4* points;
  const double* reciprocals_u;  // detail::reciprocal_knot_differences, per direction
  const double* reciprocals_v;
};

// The NURBS Book, A3.6 on the homogeneous net: the u-basis folds the p+1 rows of the span
// into temp[], then the v-basis folds temp[]. PU, PV >= 0 fix the degrees at compile time.
template <int Order, int PU, int PV>
void homogeneous_kernel(const NetView& net, int su, int sv, double u, double v, Vec4 (&skl)[Order + 1][Order + 1]) {
  constexpr int kNu = PU >= 0 ? PU + 1 : kMaxDegree + 1;
  constexpr int kNv = PV >= 0 ? PV + 1 : kMaxDegree + 1;
  const int pu = PU >= 0 ? PU : net.degree_u;
  const int pv = PV >= 0 ? PV : net.degree_v;
  double nu[(Order + 1) * kNu];
  double nv[(Order + 1) * kNv];
  const double* ru = net.reciprocals_u + (su - pu) * detail::reciprocals_per_span(pu);
  const double* rv = net.reciprocals_v + (sv - pv) * detail::reciprocals_per_span(pv);
  if constexpr (Order == 0) {
    detail::basis_functions_impl<PU>(net.knots_u, su, pu, u, nu, ru);
    detail::basis_functions_impl<PV>(net.knots_v, sv, pv, v, nv, rv);
  } else {
    detail::basis_derivatives_impl<PU>(net.knots_u, su, pu, u, Order, nu, ru);
    detail::basis_derivatives_impl<PV>(net.knots_v, sv, pv, v, Order, nv, rv);
  }
  const int nu_count = pu + 1;
  const int nv_count = pv + 1;
  const Vec4* base = net.points + static_cast<std::ptrdiff_t>((su - pu) * net.count_v + (sv - pv));
  Vec4 temp[Order + 1][kNv];
  for (int k = 0; k <= Order; ++k) {
    for (int s = 0; s < nv_count; ++s) temp[k][s].setZero();
  }
  for (int r = 0; r < nu_count; ++r) {
    const Vec4* row = base + static_cast<std::ptrdiff_t>(r * net.count_v);
    for (int k = 0; k <= Order; ++k) {
      const double b = nu[k * nu_count + r];
      for (int s = 0; s < nv_count; ++s) temp[k][s] += b * row[s];
    }
  }
  for (int k = 0; k <= Order; ++k) {
    for (int l = 0; l <= Order - k; ++l) {
      Vec4 acc = Vec4::Zero();
      for (int s = 0; s < nv_count; ++s) acc += nv[l * nv_count + s] * temp[k][s];
      skl[k][l] = acc;
    }
  }
}

}  // namespace

// Degrees 1 to 3 in each direction (nearly every surface of real models) get unrolled
// kernels; the rest share the run-time-degree kernel.
template <int Order>
void NurbsSurface::homogeneous_derivatives(double u, double v, Vec4 (&skl)[Order + 1][Order + 1]) const {
  const NetView net{knots_u_.data(), knots_v_.data(), degree_u_, degree_v_, count_v_, points_.data(),
                    reciprocals_u_.data(), reciprocals_v_.data()};
  const int su = find_span(knots_u_, degree_u_, u);
  const int sv = find_span(knots_v_, degree_v_, v);
  constexpr auto key = [](int a, int b) { return a * (kMaxDegree + 1) + b; };
  switch (key(degree_u_, degree_v_)) {
    case key(1, 1): return homogeneous_kernel<Order, 1, 1>(net, su, sv, u, v, skl);
    case key(1, 2): return homogeneous_kernel<Order, 1, 2>(net, su, sv, u, v, skl);
    case key(1, 3): return homogeneous_kernel<Order, 1, 3>(net, su, sv, u, v, skl);
    case key(2, 1): return homogeneous_kernel<Order, 2, 1>(net, su, sv, u, v, skl);
    case key(2, 2): return homogeneous_kernel<Order, 2, 2>(net, su, sv, u, v, skl);
    case key(2, 3): return homogeneous_kernel<Order, 2, 3>(net, su, sv, u, v, skl);
    case key(3, 1): return homogeneous_kernel<Order, 3, 1>(net, su, sv, u, v, skl);
    case key(3, 2): return homogeneous_kernel<Order, 3, 2>(net, su, sv, u, v, skl);
    case key(3, 3): return homogeneous_kernel<Order, 3, 3>(net, su, sv, u, v, skl);
    default: break;
  }
  homogeneous_kernel<Order, detail::kRuntimeDegree, detail::kRuntimeDegree>(net, su, sv, u, v, skl);
}

namespace {

// Euclidean derivatives from homogeneous ones; with every weight 1 they are the same.
template <int N>
void euclidean(const Vec4 (&skl)[N][N], int order, bool rational, Vec3 (&out)[N][N]) {
  if (rational) {
    detail::rational_surface_derivatives(skl, order, out);
    return;
  }
  for (int k = 0; k <= order; ++k) {
    for (int l = 0; l <= order - k; ++l) out[k][l] = skl[k][l].template head<3>();
  }
}

}  // namespace

Vec3 NurbsSurface::evaluate(double u, double v) const {
  Vec4 skl[1][1];
  homogeneous_derivatives<0>(u, v, skl);
  return skl[0][0].head<3>() / skl[0][0][3];
}

SurfaceD1 NurbsSurface::evaluate_d1(double u, double v) const {
  Vec4 skl[2][2];
  homogeneous_derivatives<1>(u, v, skl);
  Vec3 out[2][2];
  euclidean(skl, 1, rational_, out);
  return {out[0][0], out[1][0], out[0][1]};
}

SurfaceD2 NurbsSurface::evaluate_d2(double u, double v) const {
  Vec4 skl[3][3];
  homogeneous_derivatives<2>(u, v, skl);
  Vec3 out[3][3];
  euclidean(skl, 2, rational_, out);
  return {out[0][0], out[1][0], out[0][1], out[2][0], out[1][1], out[0][2]};
}

void NurbsSurface::derivatives(double u, double v, int order, Vec3 (&out)[4][4]) const {
  if (order < 0 || order > 3) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("NURBS surface: derivative order {} outside [0, 3]", order));
  }
  Vec4 skl[4][4];
  homogeneous_derivatives<3>(u, v, skl);
  euclidean(skl, order, rational_, out);
}

namespace {
// A pole: |Su| or |Sv| (or |Su x Sv| against their sum squared) below this x the sum of the two.
constexpr double kDegenerate = 1e-12;
}  // namespace

Vec3 NurbsSurface::normal(double u, double v) const {
  const SurfaceD2 d = evaluate_d2(u, v);
  Vec3 n = d.du.cross(d.dv);
  const double scale = d.du.norm() + d.dv.norm();
  // A pole: one first derivative vanishes. Near it Su ~ Suv (v - v0), so the normal's limit
  // is Suv x Sv, with the sign of the side of the domain the surface lies on.
  if (n.norm() <= kDegenerate * scale * scale) {
    if (d.du.norm() <= kDegenerate * scale) {
      const double side = (v - first_v()) <= (last_v() - v) ? 1.0 : -1.0;
      n = side * d.duv.cross(d.dv);
    } else if (d.dv.norm() <= kDegenerate * scale) {
      const double side = (u - first_u()) <= (last_u() - u) ? 1.0 : -1.0;
      n = side * d.du.cross(d.duv);
    }
  }
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3(Vec3::Zero());
}

SurfacePointNormal NurbsSurface::point_and_normal(double u, double v) const {
  const SurfaceD1 d = evaluate_d1(u, v);
  const Vec3 n = d.du.cross(d.dv);
  const double scale = d.du.norm() + d.dv.norm();
  if (n.norm() > kDegenerate * scale * scale) return {d.point, n.normalized()};
  return {d.point, normal(u, v)};
}

}  // namespace brep::geom
