#include "tests/ssi/test_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "ssi/branch_fit.hpp"

namespace brep::test {

void expect_valid(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const ssi::SsiResult& r,
                  const ssi::SsiOptions& options) {
  const double size = r.model_size;
  for (std::size_t i = 0; i < r.branches.size(); ++i) {
    const ssi::SsiBranch& br = r.branches[i];
    ASSERT_GE(br.points.size(), 2u) << "branch " << i;
    double worst = 0.0;
    for (const ssi::SsiPoint& p : br.points) {
      worst = std::max({worst, (a.evaluate(p.uv_a[0], p.uv_a[1]) - p.point).norm(),
                        (b.evaluate(p.uv_b[0], p.uv_b[1]) - p.point).norm()});
    }
    EXPECT_LE(worst, options.point_tolerance * size) << "branch " << i;
    EXPECT_TRUE(br.fit_converged) << "branch " << i;
    EXPECT_LE(br.curve_deviation, options.fit_tolerance * size) << "branch " << i;
    EXPECT_LE(std::max(br.pcurve_a_deviation, br.pcurve_b_deviation), options.fit_tolerance * size) << "branch " << i;
    // Re-measured densely, independently of the fitter's own sample places.
    const double t0 = br.curve.first_param(), t1 = br.curve.last_param();
    double dense = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = t0 + (t1 - t0) * k / 1000.0;
      const Vec3 c = br.curve.evaluate(t);
      const geom::Vec2 ua = br.pcurve_a.evaluate(t), ub = br.pcurve_b.evaluate(t);
      dense = std::max({dense, (a.evaluate(ua[0], ua[1]) - c).norm(), (b.evaluate(ub[0], ub[1]) - c).norm()});
    }
    EXPECT_LE(dense, 2.0 * options.fit_tolerance * size) << "branch " << i;
  }
}

}  // namespace brep::test
