// Surface/surface intersection against OCCT's GeomInt_IntSS (GeomAPI_IntSS) on free-form pairs:
// the same curves (two-way Hausdorff distance), and the engine's points closer to both surfaces.

#include <algorithm>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "geom/closest_point.hpp"
#include "io_step/oracle.hpp"
#include "ssi/ssi.hpp"

namespace brep {
namespace {

using geom::Vec3;

// A bicubic height field over [0, 1]^2 on a 6 x 6 net: heights up to `relief`, weights in
// [0.5, 2] when rational. `frame` maps (x, y, height) to space.
geom::NurbsSurface height_field(std::mt19937_64& rng, bool rational, double relief, const Eigen::Matrix3d& frame,
                                const Vec3& origin) {
  std::uniform_real_distribution<double> h(-relief, relief), w(0.5, 2.0);
  std::vector<Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      points.push_back(origin + frame * Vec3(i / 5.0, j / 5.0, h(rng)));
      weights.push_back(rational ? w(rng) : 1.0);
    }
  }
  const std::vector<double> knots{0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  return geom::NurbsSurface(3, 3, knots, knots, 6, 6, points, weights);
}

double distance_to_curves(const std::vector<geom::NurbsCurve3>& curves, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const geom::NurbsCurve3& c : curves) best = std::min(best, geom::closest_point(c, p).distance);
  return best;
}

double distance_to_surfaces(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const Vec3& p) {
  return std::max(geom::closest_point(a, p).distance, geom::closest_point(b, p).distance);
}

TEST(SsiOracle, FreeFormPairsAgreeWithOcct) {
  std::mt19937_64 rng(2026);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // A roughly horizontal sheet and a roughly vertical one that crosses it.
    Eigen::Matrix3d flat = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d upright;
    upright << 1, 0, 0, 0, 0, 1, 0, 1, 0;  // (x, y, h) -> (x, h, y)
    const geom::NurbsSurface a = height_field(rng, trial % 2 == 0, 0.3, flat, Vec3(0, 0, 0));
    const geom::NurbsSurface b = height_field(rng, trial % 3 == 0, 0.3, upright, Vec3(0.1 * (trial % 3), 0.5, -0.5));
    SCOPED_TRACE(fmt::format("trial {}", trial));
    const ssi::SsiResult ours = ssi::intersect(a, b);
    const io::OracleSsi occt = io::oracle_intersect(a, b, 1e-7, 200);
    if (occt.curves.empty() && ours.branches.empty()) continue;
    ASSERT_FALSE(ours.branches.empty());
    ASSERT_FALSE(occt.curves.empty());
    std::vector<geom::NurbsCurve3> our_curves;
    for (const ssi::SsiBranch& br : ours.branches) our_curves.push_back(br.curve);
    // OCCT's samples lie on our curves, our points on OCCT's curves.
    double occt_to_ours = 0.0, ours_to_occt = 0.0, our_worst = 0.0, occt_worst = 0.0;
    for (const std::vector<Vec3>& line : occt.lines) {
      for (const Vec3& p : line) {
        occt_to_ours = std::max(occt_to_ours, distance_to_curves(our_curves, p));
        occt_worst = std::max(occt_worst, distance_to_surfaces(a, b, p));
      }
    }
    for (const ssi::SsiBranch& br : ours.branches) {
      for (std::size_t k = 0; k < br.points.size(); k += 5) {
        ours_to_occt = std::max(ours_to_occt, distance_to_curves(occt.curves, br.points[k].point));
      }
      const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
      for (int k = 0; k <= 200; ++k) {
        our_worst = std::max(our_worst, distance_to_surfaces(a, b, br.curve.evaluate(t0 + (t1 - t0) * k / 200.0)));
      }
    }
    EXPECT_LE(occt_to_ours, 1e-6);
    EXPECT_LE(ours_to_occt, 1e-6);
    // The engine's fitted curves are closer to both surfaces than OCCT's.
    EXPECT_LT(our_worst, occt_worst);
    EXPECT_LE(our_worst, 1e-9 * ours.model_size);
    ++compared;
  }
  EXPECT_GE(compared, 15);
}

}  // namespace
}  // namespace brep
