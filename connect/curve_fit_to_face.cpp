#include "connect/curve_fit_to_face.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include <Eigen/SparseCore>
#include <fmt/format.h>

#include "base/error.hpp"
#include "connect/blend_net.hpp"
#include "connect/block_band_cholesky.hpp"
#include "connect/folded_ring.hpp"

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

// Unknowns, joint by joint in folded order (folded_ring.hpp: neighbouring joints at most two
// places apart): the point J_m (3) and the tangent's coordinates t_m (2) in the face's tangent
// plane there, dC/dt = E_m t_m; the tangent is in the plane by construction, which is the
// constraint normal . dC/dt = 0 solved (the null-space method).
struct Layout {
  int joints = 0;
  static constexpr int kPerJoint = 5;
  int first(int m) const { return kPerJoint * folded_position(((m % joints) + joints) % joints, joints); }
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

}  // namespace

FittedCurve curve_fit_to_face(const CurveOnBase& curve, const geom::NurbsSurface& face, int segments) {
  const Layout x{kBlendsPerSegment * segments};
  const int n = Layout::kPerJoint * x.joints;
  // The fit: the face's points at kSamples parameters of every piece, least squares. Every
  // piece has the same Hermite coefficients at its samples, so its share of the normal
  // equations over (J_m, T_m, J_m+1, T_m+1) is one 4 x 4 matrix, per coordinate, mapped onto
  // each tangent's plane.
  Eigen::Matrix4d local = Eigen::Matrix4d::Zero();
  std::array<Eigen::Vector4d, kSamples> h;
  for (int k = 0; k < kSamples; ++k) {
    const std::array<double, 4> b = hermite(static_cast<double>(k) / kSamples);
    h[static_cast<std::size_t>(k)] = Eigen::Vector4d(b[0], b[1] * kPieceSpan, b[2], b[3] * kPieceSpan);
    local += h[static_cast<std::size_t>(k)] * h[static_cast<std::size_t>(k)].transpose();
  }
  std::vector<Eigen::Matrix<double, 3, 2>> plane(static_cast<std::size_t>(x.joints));
  for (int m = 0; m < x.joints; ++m) plane[static_cast<std::size_t>(m)] = tangent_plane(face, curve.domain_curve.evaluate(kPieceSpan * m), m);
  std::vector<Eigen::Triplet<double>> equations;
  equations.reserve(static_cast<std::size_t>(x.joints) * 55);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  std::vector<std::array<Vec3, kSamples>> points(static_cast<std::size_t>(x.joints));
  for (int piece = 0; piece < x.joints; ++piece) {
    std::array<Vec3, kSamples>& p = points[static_cast<std::size_t>(piece)];
    std::array<Vec3, 4> pulled{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // sum_k h_k[i] p_k
    for (int k = 0; k < kSamples; ++k) {
      const Vec2 uv = curve.domain_curve.evaluate(kPieceSpan * (piece + static_cast<double>(k) / kSamples));
      p[static_cast<std::size_t>(k)] = face.evaluate(uv.x(), uv.y());
      for (int i = 0; i < 4; ++i) pulled[static_cast<std::size_t>(i)] += h[static_cast<std::size_t>(k)][i] * p[static_cast<std::size_t>(k)];
    }
    // Hermite term i as a map from its unknowns: J (the identity on 3) or T (the plane, on 2).
    // The piece's share over (J_m, t_m, J_m+1, t_m+1), 10 unknowns, its lower triangle scattered.
    Eigen::Matrix<double, 3, 10> maps = Eigen::Matrix<double, 3, 10>::Zero();
    maps.block<3, 3>(0, 0).setIdentity();
    maps.block<3, 2>(0, 3) = plane[static_cast<std::size_t>(piece)];
    maps.block<3, 3>(0, 5).setIdentity();
    maps.block<3, 2>(0, 8) = plane[static_cast<std::size_t>((piece + 1) % x.joints)];
    constexpr std::array<int, 4> kFirst{0, 3, 5, 8}, kSize{3, 2, 3, 2};
    Eigen::Matrix<double, 10, 10> share;
    Eigen::Matrix<double, 10, 1> pull;
    for (int i = 0; i < 4; ++i) {
      const auto pi = maps.middleCols(kFirst[static_cast<std::size_t>(i)], kSize[static_cast<std::size_t>(i)]);
      pull.segment(kFirst[static_cast<std::size_t>(i)], kSize[static_cast<std::size_t>(i)]) = pi.transpose() * pulled[static_cast<std::size_t>(i)];
      for (int j = 0; j < 4; ++j) {
        const auto pj = maps.middleCols(kFirst[static_cast<std::size_t>(j)], kSize[static_cast<std::size_t>(j)]);
        share.block(kFirst[static_cast<std::size_t>(i)], kFirst[static_cast<std::size_t>(j)], kSize[static_cast<std::size_t>(i)],
                    kSize[static_cast<std::size_t>(j)]) = local(i, j) * pi.transpose() * pj;
      }
    }
    std::array<int, 10> unknown{};
    for (int r = 0; r < 10; ++r) unknown[static_cast<std::size_t>(r)] = x.first(piece + r / 5) + r % 5;
    for (int r = 0; r < 10; ++r) {
      f[unknown[static_cast<std::size_t>(r)]] += pull[r];
      for (int c = 0; c < 10; ++c) {
        if (unknown[static_cast<std::size_t>(r)] >= unknown[static_cast<std::size_t>(c)]) {
          equations.emplace_back(unknown[static_cast<std::size_t>(r)], unknown[static_cast<std::size_t>(c)], share(r, c));
        }
      }
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(equations.begin(), equations.end());
  const BlockBandCholesky factor(a, folded_pair_sizes(x.joints, Layout::kPerJoint));
  if (!factor.ok()) throw Error(ErrorCode::kSingular, "curve fit: the least-squares system is singular");
  const Eigen::VectorXd q = factor.solve(f);
  if (!q.allFinite()) throw Error(ErrorCode::kSingular, "curve fit: the least-squares solve failed");
  // Bezier pieces with triple knots: J_m, J_m + span T_m / 3, J_m+1 - span T_m+1 / 3, J_m+1.
  auto joint = [&](int j) { return Vec3(q.segment<3>(x.first(j))); };
  auto tangent = [&](int j) { return Vec3(plane[static_cast<std::size_t>(j % x.joints)] * q.segment<2>(x.first(j) + 3)); };
  double gap = 0.0;
  for (int j = 0; j < x.joints; ++j) {
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector4d& w = h[static_cast<std::size_t>(k)];
      const Vec3 c = w[0] * joint(j) + w[1] * tangent(j) + w[2] * joint(j + 1) + w[3] * tangent(j + 1);
      gap = std::max(gap, (c - points[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)]).norm());
    }
  }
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
