#include "connect/curve_fit_to_face.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"
#include "connect/blend_net.hpp"
#include "connect/ring_block_cholesky.hpp"

namespace brep::connect {

namespace {

using geom::Vec2;
using geom::Vec3;

constexpr double kPieceSpan = 1.0 / kBlendsPerSegment;
constexpr int kSamples = kSamplesPerBlend;  // fitted points per piece (4 unknowns per coordinate and piece)

// Cubic Hermite basis at s in [0, 1]: C(s) = h0 J_a + h1 dC/ds(a) + h2 J_b + h3 dC/ds(b).
std::array<double, 4> hermite(double s) {
  return {2 * s * s * s - 3 * s * s + 1, s * s * s - 2 * s * s + s, -2 * s * s * s + 3 * s * s, s * s * s - s * s};
}

// Unknowns, joint by joint around the ring: the point J_m (3) and the tangent's coordinates t_m
// (2) in the face's tangent plane there, dC/dt = E_m t_m; the tangent is in the plane by
// construction, which is the constraint normal . dC/dt = 0 solved (the null-space method).
struct Layout {
  int joints = 0;
  static constexpr int kPerJoint = 5;
  int first(int m) const { return kPerJoint * (((m % joints) + joints) % joints); }
};

// An orthonormal basis of the face's tangent plane at `uv`; throws brep::Error where the face
// has no normal.
Eigen::Matrix<double, 3, 2> tangent_plane(const geom::NurbsSurface& face, const Vec2& uv, int joint) {
  const geom::SurfaceD1 d = face.evaluate_d1(uv.x(), uv.y());
  const Vec3 normal = d.du.cross(d.dv);
  if (!(normal.norm() > 0.0) || !normal.allFinite()) {
    throw Error(ErrorCode::kSingular,
                fmt::format("curve fit: the face has no normal at joint {} ({:.6g}, {:.6g}) of the curve", joint, uv.x(), uv.y()));
  }
  Eigen::Matrix<double, 3, 2> e;
  e.col(0) = d.du.normalized();
  e.col(1) = normal.normalized().cross(e.col(0));
  return e;
}

// The Hermite coefficients at every piece's samples (the same for every piece: equal spans),
// and their Gram matrix, each piece's share of the normal equations per coordinate over
// (J_m, T_m, J_m+1, T_m+1).
struct Samples {
  std::array<Eigen::Vector4d, kSamples> h;
  Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
};

Samples hermite_samples() {
  Samples out;
  for (int k = 0; k < kSamples; ++k) {
    const std::array<double, 4> b = hermite(static_cast<double>(k) / kSamples);
    out.h[static_cast<std::size_t>(k)] = Eigen::Vector4d(b[0], b[1] * kPieceSpan, b[2], b[3] * kPieceSpan);
    out.gram += out.h[static_cast<std::size_t>(k)] * out.h[static_cast<std::size_t>(k)].transpose();
  }
  return out;
}

// One piece's share of the normal equations over its 10 unknowns (J_m, t_m, J_m+1, t_m+1), and
// the face's points it fits.
struct PieceShare {
  PieceShare() {}  // uninitialised (not zeroed): piece_share writes every field
  Eigen::Matrix<double, 10, 10> matrix;
  Eigen::Matrix<double, 10, 1> pull;
  std::array<Vec3, kSamples> points;
};

PieceShare piece_share(const Samples& s, const BlendSamples& domain, const geom::NurbsSurface& face, int piece,
                       const Eigen::Matrix<double, 3, 2>& plane_a, const Eigen::Matrix<double, 3, 2>& plane_b) {
  PieceShare out;
  std::array<Vec3, 4> pulled{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // sum_k h_k[i] p_k
  for (int k = 0; k < kSamples; ++k) {
    const Vec2 uv = domain.at(piece, k);
    const Vec3& p = out.points[static_cast<std::size_t>(k)] = face.evaluate(uv.x(), uv.y());
    for (int i = 0; i < 4; ++i) pulled[static_cast<std::size_t>(i)] += s.h[static_cast<std::size_t>(k)][i] * p;
  }
  // Hermite term i maps its unknowns: J as they are (3), T = E t from the plane's (2).
  const std::array<const Eigen::Matrix<double, 3, 2>*, 4> plane{nullptr, &plane_a, nullptr, &plane_b};
  constexpr std::array<int, 4> kFirst{0, 3, 5, 8};
  for (std::size_t i = 0; i < 4; ++i) {
    if (i % 2 == 0) {
      out.pull.segment<3>(kFirst[i]) = pulled[i];
    } else {
      out.pull.segment<2>(kFirst[i]) = plane[i]->transpose() * pulled[i];
    }
    for (std::size_t j = 0; j < 4; ++j) {
      const double g = s.gram(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      if (i % 2 == 0 && j % 2 == 0) {
        out.matrix.block<3, 3>(kFirst[i], kFirst[j]) = g * Eigen::Matrix3d::Identity();
      } else if (i % 2 == 0) {
        out.matrix.block<3, 2>(kFirst[i], kFirst[j]) = g * *plane[j];
      } else if (j % 2 == 0) {
        out.matrix.block<2, 3>(kFirst[i], kFirst[j]) = g * plane[i]->transpose();
      } else {
        out.matrix.block<2, 2>(kFirst[i], kFirst[j]) = g * plane[i]->transpose() * *plane[j];
      }
    }
  }
  return out;
}

}  // namespace

FittedCurve curve_fit_to_face(const CurveOnBase& curve, const geom::NurbsSurface& face, int segments) {
  const Layout x{kBlendsPerSegment * segments};
  const int n = Layout::kPerJoint * x.joints;
  const Samples s = hermite_samples();
  const BlendSamples domain(curve, segments, kSamples);
  // The face's tangent planes and the pieces' shares, in parallel; then the shares summed in
  // order (the same sums whatever the threads).
  std::vector<Eigen::Matrix<double, 3, 2>> plane(static_cast<std::size_t>(x.joints));
  tbb::parallel_for(0, x.joints, [&](int m) {
    plane[static_cast<std::size_t>(m)] = tangent_plane(face, domain.at(m, 0), m);
  });
  std::vector<PieceShare> shares(static_cast<std::size_t>(x.joints));
  tbb::parallel_for(0, x.joints, [&](int piece) {
    shares[static_cast<std::size_t>(piece)] = piece_share(s, domain, face, piece, plane[static_cast<std::size_t>(piece)],
                                                          plane[static_cast<std::size_t>((piece + 1) % x.joints)]);
  });
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (int piece = 0; piece < x.joints; ++piece) {
    for (int r = 0; r < 10; ++r) f[x.first(piece + r / 5) + r % 5] += shares[static_cast<std::size_t>(piece)].pull[r];
  }
  // The normal equations: joint m's block gathers piece m's share at its start and piece m - 1's
  // at its end; piece m couples joints m and m + 1.
  constexpr int kPerJoint = Layout::kPerJoint;
  using Block = RingBlockCholesky<kPerJoint>::Block;
  std::vector<Block> diagonal(static_cast<std::size_t>(x.joints)), coupling(static_cast<std::size_t>(x.joints));
  for (int m = 0; m < x.joints; ++m) {
    const auto& here = shares[static_cast<std::size_t>(m)].matrix;
    const auto& before = shares[static_cast<std::size_t>((m + x.joints - 1) % x.joints)].matrix;
    diagonal[static_cast<std::size_t>(m)] = here.block<kPerJoint, kPerJoint>(0, 0) + before.block<kPerJoint, kPerJoint>(kPerJoint, kPerJoint);
    coupling[static_cast<std::size_t>(m)] = here.block<kPerJoint, kPerJoint>(kPerJoint, 0);
  }
  const RingBlockCholesky<kPerJoint> factor(diagonal, coupling);
  if (!factor.ok()) throw Error(ErrorCode::kSingular, "curve fit: the least-squares system is singular");
  const Eigen::VectorXd q = factor.solve(f);
  if (!q.allFinite()) throw Error(ErrorCode::kSingular, "curve fit: the least-squares solve failed");
  // Each joint's point and tangent once (the pieces either side share them).
  std::vector<Vec3> joints(static_cast<std::size_t>(x.joints)), tangents(static_cast<std::size_t>(x.joints));
  for (int j = 0; j < x.joints; ++j) {
    joints[static_cast<std::size_t>(j)] = q.segment<3>(x.first(j));
    tangents[static_cast<std::size_t>(j)] = plane[static_cast<std::size_t>(j)] * q.segment<2>(x.first(j) + 3);
  }
  auto joint = [&](int j) -> const Vec3& { return joints[static_cast<std::size_t>(j % x.joints)]; };
  auto tangent = [&](int j) -> const Vec3& { return tangents[static_cast<std::size_t>(j % x.joints)]; };
  double gap = 0.0;
  for (int j = 0; j < x.joints; ++j) {
    const Vec3 &ja = joint(j), &ta = tangent(j), &jb = joint(j + 1), &tb = tangent(j + 1);
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d& w = s.h[static_cast<std::size_t>(k)];
      const Vec3 c = w[0] * ja + w[1] * ta + w[2] * jb + w[3] * tb;
      gap = std::max(gap, (c - shares[static_cast<std::size_t>(j)].points[static_cast<std::size_t>(k)]).norm());
    }
  }
  // Bezier pieces with triple knots: J_m, J_m + span T_m / 3, J_m+1 - span T_m+1 / 3, J_m+1.
  std::vector<double> knots{0, 0, 0, 0};
  std::vector<Vec3> control;
  for (int j = 0; j < x.joints; ++j) {
    control.push_back(joint(j));
    control.push_back(joint(j) + kPieceSpan / 3 * tangent(j));
    control.push_back(joint(j + 1) - kPieceSpan / 3 * tangent(j + 1));
    for (int k = 0; k < 3; ++k) knots.push_back(kPieceSpan * (j + 1));
  }
  control.push_back(joint(0));
  knots.push_back(kPieceSpan * x.joints);
  return {.curve = geom::NurbsCurve3(3, std::move(knots), std::move(control)), .gap = gap};
}

}  // namespace brep::connect
