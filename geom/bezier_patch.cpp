#include "geom/bezier_patch.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/de_casteljau.hpp"

namespace brep::geom {

BezierPatch::BezierPatch(int degree_u, int degree_v, std::vector<Vec4> points, double u0, double u1, double v0,
                         double v1)
    : degree_u_(degree_u), degree_v_(degree_v), points_(std::move(points)), u0_(u0), u1_(u1), v0_(v0), v1_(v1) {
  if (degree_u < 1 || degree_v < 1 || degree_u > kMaxDegree || degree_v > kMaxDegree ||
      points_.size() != static_cast<std::size_t>((degree_u + 1) * (degree_v + 1)) || !(u0 < u1) || !(v0 < v1)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("Bezier patch: {} points for degrees ({}, {}) on [{}, {}] x [{}, {}]", points_.size(),
                            degree_u, degree_v, u0, u1, v0, v1));
  }
}

Vec3 BezierPatch::control_point(int i, int j) const {
  const Vec4& h = homogeneous_point(i, j);
  return h.head<3>() / h[3];
}

Vec3 BezierPatch::evaluate(double u, double v) const {
  const double s = (u - u0_) / (u1_ - u0_);
  const double t = (v - v0_) / (v1_ - v0_);
  Vec4 column[kMaxDegree + 1];
  for (int i = 0; i <= degree_u_; ++i) {
    column[i] = detail::de_casteljau_point(&points_[static_cast<std::size_t>(i * (degree_v_ + 1))], 1, degree_v_, t);
  }
  const Vec4 h = detail::de_casteljau_point(column, 1, degree_u_, s);
  return h.head<3>() / h[3];
}

std::pair<BezierPatch, BezierPatch> BezierPatch::split(Direction d, double t) const {
  std::vector<Vec4> a(points_.size());
  std::vector<Vec4> b(points_.size());
  const int nv = degree_v_ + 1;
  if (d == Direction::kU) {
    const double s = (t - u0_) / (u1_ - u0_);
    for (int j = 0; j < nv; ++j) {
      detail::de_casteljau_split(&points_[static_cast<std::size_t>(j)], nv, degree_u_, s, &a[static_cast<std::size_t>(j)],
                                 &b[static_cast<std::size_t>(j)]);
    }
    return {BezierPatch(degree_u_, degree_v_, std::move(a), u0_, t, v0_, v1_),
            BezierPatch(degree_u_, degree_v_, std::move(b), t, u1_, v0_, v1_)};
  }
  const double s = (t - v0_) / (v1_ - v0_);
  for (int i = 0; i <= degree_u_; ++i) {
    const auto row = static_cast<std::size_t>(i * nv);
    detail::de_casteljau_split(&points_[row], 1, degree_v_, s, &a[row], &b[row]);
  }
  return {BezierPatch(degree_u_, degree_v_, std::move(a), u0_, u1_, v0_, t),
          BezierPatch(degree_u_, degree_v_, std::move(b), u0_, u1_, t, v1_)};
}

Box3 BezierPatch::control_box() const {
  Box3 box;
  for (const Vec4& h : points_) box.extend(Vec3(h.head<3>() / h[3]));
  return box;
}

double BezierPatch::flatness() const {
  const Vec3 c00 = control_point(0, 0);
  const Vec3 c10 = control_point(degree_u_, 0);
  const Vec3 c01 = control_point(0, degree_v_);
  const Vec3 c11 = control_point(degree_u_, degree_v_);
  double worst = 0.0;
  for (int i = 0; i <= degree_u_; ++i) {
    const double s = static_cast<double>(i) / degree_u_;
    for (int j = 0; j <= degree_v_; ++j) {
      const double t = static_cast<double>(j) / degree_v_;
      const Vec3 bilinear = (1 - s) * ((1 - t) * c00 + t * c01) + s * ((1 - t) * c10 + t * c11);
      worst = std::max(worst, (control_point(i, j) - bilinear).norm());
    }
  }
  return worst;
}

NurbsSurface BezierPatch::to_nurbs() const {
  std::vector<double> ku(static_cast<std::size_t>(degree_u_ + 1), u0_);
  ku.insert(ku.end(), static_cast<std::size_t>(degree_u_ + 1), u1_);
  std::vector<double> kv(static_cast<std::size_t>(degree_v_ + 1), v0_);
  kv.insert(kv.end(), static_cast<std::size_t>(degree_v_ + 1), v1_);
  return NurbsSurface::from_homogeneous(degree_u_, degree_v_, std::move(ku), std::move(kv), degree_u_ + 1,
                                        degree_v_ + 1, points_);
}

}  // namespace brep::geom
