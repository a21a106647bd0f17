#include "connect/curve_fit_to_face.hpp"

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
  // The fit: the face's points at kSamples parameters of every piece, least squares.
  std::vector<Eigen::Triplet<double>> fit;
  std::vector<double> target;
  for (int piece = 0; piece < x.joints; ++piece) {
    for (int k = 0; k < kSamples; ++k) {
      const double s = static_cast<double>(k) / kSamples;
      const Vec2 uv = curve.domain_curve.evaluate(kPieceSpan * (piece + s));
      const Vec3 p = face.evaluate(uv.x(), uv.y());
      const std::array<double, 4> h = hermite(s);
      for (int c = 0; c < 3; ++c) {
        const int row = static_cast<int>(target.size());
        fit.emplace_back(row, x.point(piece, c), h[0]);
        fit.emplace_back(row, x.tangent(piece, c), h[1] * kPieceSpan);
        fit.emplace_back(row, x.point(piece + 1, c), h[2]);
        fit.emplace_back(row, x.tangent(piece + 1, c), h[3] * kPieceSpan);
        target.push_back(p[c]);
      }
    }
  }
  Eigen::SparseMatrix<double> m(static_cast<Eigen::Index>(target.size()), n);
  m.setFromTriplets(fit.begin(), fit.end());
  const Eigen::Map<const Eigen::VectorXd> y(target.data(), static_cast<Eigen::Index>(target.size()));
  const Eigen::SparseMatrix<double> a = m.transpose() * m;
  const Eigen::MatrixXd f = m.transpose() * y;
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

}  // namespace brep::connect
