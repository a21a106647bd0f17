#include "connect/curve_fit_to_face.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include <fmt/format.h>

#include "connect/blend_net.hpp"
#include "connect/constrained_minimum.hpp"

namespace brep::connect {

namespace {

using geom::Vec2;
using geom::Vec3;

constexpr double kPieceSpan = 1.0 / kBlendsPerSegment;
constexpr int kSamples = 6;  // fitted points per piece: 4 unknowns per coordinate and piece

// Cubic Hermite basis at s in [0, 1]: C(s) = h0 J_a + h1 dC/ds(a) + h2 J_b + h3 dC/ds(b).
std::array<double, 4> hermite(double s) {
  return {2 * s * s * s - 3 * s * s + 1, s * s * s - 2 * s * s + s, -2 * s * s * s + 3 * s * s, s * s * s - s * s};
}

// Unknowns: joint m's point (6m .. 6m + 2) and tangent dC/dt (6m + 3 .. 6m + 5), m modulo the
// joints of the closed curve.
struct Layout {
  int joints = 0;
  int point(int m, int d) const { return 6 * (((m % joints) + joints) % joints) + d; }
  int tangent(int m, int d) const { return point(m, d) + 3; }
};

}  // namespace

geom::NurbsCurve3 curve_fit_to_face(const CurveOnBase& curve, const geom::NurbsSurface& face, int segments) {
  const Layout x{kBlendsPerSegment * segments};
  const int n = 6 * x.joints;
  // The fit: the face's points at kSamples parameters of every piece, least squares. Every
  // piece has the same Hermite coefficients at its samples, so its share of the normal
  // equations is one 4 x 4 matrix, per coordinate, over (J_m, T_m, J_m+1, T_m+1).
  Eigen::Matrix4d local = Eigen::Matrix4d::Zero();
  std::array<Eigen::Vector4d, kSamples> h;
  for (int k = 0; k < kSamples; ++k) {
    const std::array<double, 4> b = hermite(static_cast<double>(k) / kSamples);
    h[static_cast<std::size_t>(k)] = Eigen::Vector4d(b[0], b[1] * kPieceSpan, b[2], b[3] * kPieceSpan);
    local += h[static_cast<std::size_t>(k)] * h[static_cast<std::size_t>(k)].transpose();
  }
  std::vector<Eigen::Triplet<double>> equations;
  equations.reserve(static_cast<std::size_t>(x.joints) * 3 * 16);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n, 1);
  for (int piece = 0; piece < x.joints; ++piece) {
    std::array<Vec3, kSamples> p;
    for (int k = 0; k < kSamples; ++k) {
      const Vec2 uv = curve.domain_curve.evaluate(kPieceSpan * (piece + static_cast<double>(k) / kSamples));
      p[static_cast<std::size_t>(k)] = face.evaluate(uv.x(), uv.y());
    }
    for (int c = 0; c < 3; ++c) {
      const std::array<int, 4> unknown{x.point(piece, c), x.tangent(piece, c), x.point(piece + 1, c), x.tangent(piece + 1, c)};
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) equations.emplace_back(unknown[static_cast<std::size_t>(a)], unknown[static_cast<std::size_t>(b)], local(a, b));
        for (int k = 0; k < kSamples; ++k) {
          f(unknown[static_cast<std::size_t>(a)], 0) += h[static_cast<std::size_t>(k)][a] * p[static_cast<std::size_t>(k)][c];
        }
      }
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(equations.begin(), equations.end());
  // Held: normal . dC/dt = 0 at every joint, the face's unit normal there.
  std::vector<Eigen::Triplet<double>> held;
  for (int joint = 0; joint < x.joints; ++joint) {
    const Vec2 uv = curve.domain_curve.evaluate(kPieceSpan * joint);
    const geom::SurfaceD1 d = face.evaluate_d1(uv.x(), uv.y());
    const Vec3 normal = d.du.cross(d.dv).normalized();
    for (int c = 0; c < 3; ++c) held.emplace_back(joint, x.tangent(joint, c), normal[c]);
  }
  Eigen::SparseMatrix<double> b(x.joints, n);
  b.setFromTriplets(held.begin(), held.end());
  const Eigen::VectorXd q =
      constrained_quadratic_minimum(a, f, b, Eigen::MatrixXd::Zero(x.joints, 1), {.dependence = 0.0, .residual = 1e-12},
                                    [](int joint) { return fmt::format("the curve's tangent in the face at joint {}", joint); })
          .x.col(0);
  // Bezier pieces with triple knots: J_m, J_m + span T_m / 3, J_m+1 - span T_m+1 / 3, J_m+1.
  auto joint = [&](int j) { return Vec3(q[x.point(j, 0)], q[x.point(j, 1)], q[x.point(j, 2)]); };
  auto tangent = [&](int j) { return Vec3(q[x.tangent(j, 0)], q[x.tangent(j, 1)], q[x.tangent(j, 2)]); };
  std::vector<double> knots{0, 0, 0, 0};
  std::vector<Vec3> points;
  for (int j = 0; j < x.joints; ++j) {
    points.push_back(joint(j));
    points.push_back(joint(j) + kPieceSpan / 3 * tangent(j));
    points.push_back(joint(j + 1) - kPieceSpan / 3 * tangent(j + 1));
    for (int k = 0; k < 3; ++k) knots.push_back(kPieceSpan * (j + 1));
  }
  points.push_back(joint(0));
  knots.push_back(kPieceSpan * x.joints);
  return geom::NurbsCurve3(3, std::move(knots), std::move(points));
}

double fit_gap(const geom::NurbsCurve3& fitted, const CurveOnBase& curve, const geom::NurbsSurface& face, int segments,
               int samples) {
  double gap = 0.0;
  const int pieces = kBlendsPerSegment * segments;
  for (int piece = 0; piece < pieces; ++piece) {
    for (int k = 0; k < samples; ++k) {
      const double t = kPieceSpan * (piece + static_cast<double>(k) / samples);
      const Vec2 uv = curve.domain_curve.evaluate(t);
      gap = std::max(gap, (fitted.evaluate(t) - face.evaluate(uv.x(), uv.y())).norm());
    }
  }
  return gap;
}

}  // namespace brep::connect
