#include "ssi/contact.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace brep::ssi {

namespace {

// The least-norm solution of j x = r, singular values below 1e-8 of the largest dropped
// (through the eigenvectors of j^T j); nullopt when j vanishes.
std::optional<Vec2> least_norm_solve(const Eigen::Matrix2d& j, const Vec2& r) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
  eigen.computeDirect(j.transpose() * j);
  const Vec2 lambda = eigen.eigenvalues();  // ascending
  if (!(lambda[1] > 0.0)) return std::nullopt;
  const Vec2 g = j.transpose() * r;
  Vec2 x = Vec2::Zero();
  for (int k = 0; k < 2; ++k) {
    if (lambda[k] <= 1e-16 * lambda[1]) continue;  // (1e-8)^2: squared singular values
    const Vec2 v = eigen.eigenvectors().col(k);
    x += v * (v.dot(g) / lambda[k]);
  }
  return x;
}

}  // namespace

std::optional<std::pair<Vec2, Vec2>> parallel_residual(const SurfacePair& s, const Vec2& uv, const Vec2& foot_start) {
  const geom::SurfaceD1 a = s.a().evaluate_d1(uv[0], uv[1]);
  const Vec2 foot = local_foot(s.b(), foot_start, a.point);
  // The normal at the true nearest point, across B's seam when a's point lies beyond it (a
  // tangent curve along the seam, probed by finite differences); the foot carried on stays
  // on this side, so that a trace still ends at the seam.
  const Vec2 nearest = s.foot_across_b_seam(foot, a.point);
  const Vec3 nb = s.b().normal(nearest[0], nearest[1]);
  return std::pair{Vec2(nb.dot(a.du) / a.du.norm(), nb.dot(a.dv) / a.dv.norm()), foot};
}

std::optional<State> parallel_normals_point(const SurfacePair& s, const geom::BezierPatch& pa,
                                            const geom::BezierPatch& pb, double fu, double fv) {
  const double gu = 0.5 * (pa.u1() - pa.u0()), gv = 0.5 * (pa.v1() - pa.v0());
  Vec2 uv(pa.u0() + fu * (pa.u1() - pa.u0()), pa.v0() + fv * (pa.v1() - pa.v0()));
  // B's foot point starts from the nearest of a few places in its leaf.
  Vec2 foot(0.5 * (pb.u0() + pb.u1()), 0.5 * (pb.v0() + pb.v1()));
  {
    const Vec3 p = s.a().evaluate(uv[0], uv[1]);
    double best = (pb.evaluate(foot[0], foot[1]) - p).norm();
    for (double gu2 : {0.25, 0.75}) {
      for (double gv2 : {0.25, 0.75}) {
        const Vec2 c(pb.u0() + gu2 * (pb.u1() - pb.u0()), pb.v0() + gv2 * (pb.v1() - pb.v0()));
        const double d = (pb.evaluate(c[0], c[1]) - p).norm();
        if (d < best) {
          best = d;
          foot = c;
        }
      }
    }
  }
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
    // Least-norm steps: along a tangent curve the parallel points form a curve and J has
    // rank one; the step then goes straight to the nearest of them.
    const std::optional<Vec2> step_or = least_norm_solve(j, r->first);
    if (!step_or) return std::nullopt;
    const Vec2 step = *step_or;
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

RelativeCurvature relative_curvature(const SurfacePair& s, const State& x) {
  const PairFrame f = s.frame(x);
  const Vec3 n = f.na;
  RelativeCurvature rc;
  // A common orthonormal tangent basis, and each surface's second fundamental form in it
  // (both with A's normal).
  rc.e1 = f.a.du.normalized();
  rc.e2 = n.cross(rc.e1).normalized();
  auto form = [&](const geom::SurfaceD2& d) {
    Eigen::Matrix<double, 3, 2> j;
    j << d.du, d.dv;
    Eigen::Matrix<double, 3, 2> e;
    e << rc.e1, rc.e2;
    // Parameter rates of the basis directions: (J^T J)^-1 J^T e.
    const Eigen::Matrix2d rates = (j.transpose() * j).ldlt().solve(j.transpose() * e);
    Eigen::Matrix2d second;
    second << d.duu.dot(n), d.duv.dot(n), d.duv.dot(n), d.dvv.dot(n);
    return Eigen::Matrix2d(rates.transpose() * second * rates);
  };
  const Eigen::Matrix2d ia = form(f.a), ib = form(f.b);
  rc.d = ia - ib;
  rc.scale = std::max({ia.norm(), ib.norm(), 1e-300});
  return rc;
}

Vec3 tangent_curve_direction(const RelativeCurvature& rc) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
  eigen.computeDirect(rc.d);
  const Eigen::Index k = std::abs(eigen.eigenvalues()[0]) <= std::abs(eigen.eigenvalues()[1]) ? 0 : 1;
  const Vec2 v = eigen.eigenvectors().col(k);
  return (v[0] * rc.e1 + v[1] * rc.e2).normalized();
}

SsiNode::Kind classify_contact(const SurfacePair& s, const State& x) {
  const RelativeCurvature rc = relative_curvature(s, x);
  const double det = rc.d.determinant() / (rc.scale * rc.scale);
  // Relative curvatures below this fraction of the surfaces' own are taken as zero: the
  // contact is of higher order along a direction (a tangent curve) or everywhere.
  constexpr double kDegenerate = 1e-6;
  if (det > kDegenerate) return SsiNode::Kind::kTangentPoint;
  if (det < -kDegenerate) return SsiNode::Kind::kCrossing;
  return SsiNode::Kind::kTangentContact;
}

}  // namespace brep::ssi
