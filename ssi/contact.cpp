#include "ssi/contact.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace brep::ssi {

namespace {

// The foot point of p on B near (u, v): Gauss-Newton on |B(u, v) - p|, kept in B's domain.
std::optional<Vec2> foot_point(const SurfacePair& s, const Vec3& p, Vec2 uv, int iterations) {
  const geom::NurbsSurface& b = s.b();
  for (int k = 0; k < iterations; ++k) {
    const geom::SurfaceD1 d = b.evaluate_d1(uv[0], uv[1]);
    Eigen::Matrix<double, 3, 2> j;
    j << d.du, d.dv;
    const Eigen::Matrix2d n = j.transpose() * j;
    const Vec2 g = j.transpose() * (d.point - p);
    if (!(std::abs(n.determinant()) > 0.0)) return std::nullopt;
    const Vec2 step = n.ldlt().solve(g);
    uv -= step;
    uv[0] = std::clamp(uv[0], b.first_u(), b.last_u());
    uv[1] = std::clamp(uv[1], b.first_v(), b.last_v());
    if (step.norm() <= 1e-15 * (1.0 + uv.norm())) return uv;
  }
  return uv;
}

// na . B-tangents at A(uv)'s foot point: zero where the normals are parallel.
std::optional<std::pair<Vec2, Vec2>> parallel_residual(const SurfacePair& s, const Vec2& uv, const Vec2& foot_start) {
  const geom::SurfaceD1 a = s.a().evaluate_d1(uv[0], uv[1]);
  const std::optional<Vec2> foot = foot_point(s, a.point, foot_start, 30);
  if (!foot) return std::nullopt;
  const Vec3 nb = s.b().normal((*foot)[0], (*foot)[1]);
  return std::pair{Vec2(nb.dot(a.du) / a.du.norm(), nb.dot(a.dv) / a.dv.norm()), *foot};
}

}  // namespace

std::optional<State> parallel_normals_point(const SurfacePair& s, const geom::BezierPatch& pa,
                                            const geom::BezierPatch& pb) {
  const double gu = 0.5 * (pa.u1() - pa.u0()), gv = 0.5 * (pa.v1() - pa.v0());
  Vec2 uv(0.5 * (pa.u0() + pa.u1()), 0.5 * (pa.v0() + pa.v1()));
  Vec2 foot(0.5 * (pb.u0() + pb.u1()), 0.5 * (pb.v0() + pb.v1()));
  const double hu = 1e-7 * (pa.u1() - pa.u0()), hv = 1e-7 * (pa.v1() - pa.v0());
  for (int k = 0; k < 30; ++k) {
    const auto r = parallel_residual(s, uv, foot);
    if (!r) return std::nullopt;
    foot = r->second;
    if (r->first.norm() <= 1e-14) break;
    const auto ru = parallel_residual(s, uv + Vec2(hu, 0.0), foot);
    const auto rv = parallel_residual(s, uv + Vec2(0.0, hv), foot);
    if (!ru || !rv) return std::nullopt;
    Eigen::Matrix2d j;
    j.col(0) = (ru->first - r->first) / hu;
    j.col(1) = (rv->first - r->first) / hv;
    if (!(std::abs(j.determinant()) > 0.0)) return std::nullopt;
    const Vec2 step = j.partialPivLu().solve(r->first);
    uv -= step;
    if (!uv.allFinite()) return std::nullopt;
    // Kept within the leaf grown by half its size on every side.
    if (uv[0] < pa.u0() - gu || uv[0] > pa.u1() + gu || uv[1] < pa.v0() - gv || uv[1] > pa.v1() + gv) {
      return std::nullopt;
    }
    if (std::abs(step[0]) <= 1e-14 * (pa.u1() - pa.u0()) && std::abs(step[1]) <= 1e-14 * (pa.v1() - pa.v0())) break;
  }
  uv[0] = std::clamp(uv[0], s.a().first_u(), s.a().last_u());
  uv[1] = std::clamp(uv[1], s.a().first_v(), s.a().last_v());
  const auto r = parallel_residual(s, uv, foot);
  if (!r || r->first.norm() > 1e-6) return std::nullopt;
  return State(uv[0], uv[1], r->second[0], r->second[1]);
}

SsiNode::Kind classify_contact(const SurfacePair& s, const State& x) {
  const PairFrame f = s.frame(x);
  const Vec3 n = f.na;
  // A common orthonormal tangent basis, and each surface's second fundamental form in it.
  const Vec3 e1 = f.a.du.normalized();
  const Vec3 e2 = n.cross(e1).normalized();
  auto form = [&](const geom::SurfaceD2& d) {
    Eigen::Matrix<double, 3, 2> j;
    j << d.du, d.dv;
    Eigen::Matrix<double, 3, 2> e;
    e << e1, e2;
    // Parameter rates of the basis directions: (J^T J)^-1 J^T e.
    const Eigen::Matrix2d rates = (j.transpose() * j).ldlt().solve(j.transpose() * e);
    Eigen::Matrix2d second;
    second << d.duu.dot(n), d.duv.dot(n), d.duv.dot(n), d.dvv.dot(n);
    return Eigen::Matrix2d(rates.transpose() * second * rates);
  };
  const Eigen::Matrix2d ia = form(f.a), ib = form(f.b);
  const Eigen::Matrix2d d = ia - ib;
  const double scale = std::max({ia.norm(), ib.norm(), 1e-300});
  const double det = d.determinant() / (scale * scale);
  // Relative curvatures below this fraction of the surfaces' own are taken as zero: the
  // contact is of higher order along a direction (a tangent curve) or everywhere.
  constexpr double kDegenerate = 1e-6;
  if (det > kDegenerate) return SsiNode::Kind::kTangentPoint;
  if (det < -kDegenerate) return SsiNode::Kind::kCrossing;
  return SsiNode::Kind::kTangentContact;
}

}  // namespace brep::ssi
