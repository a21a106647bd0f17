// Hierarchical spline surfaces: refinement keeps the surface, edits keep the original
// continuity across every level boundary, the levels' regions tile the domain once, and the
// trimmed shell is linked; bad edits are refused and change nothing.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "brep/validity.hpp"
#include "hss/continuity.hpp"
#include "hss/hierarchical_surface.hpp"
#include "hss/rectilinear_boundaries.hpp"
#include "hss/trimmed_levels.hpp"

namespace brep::hss {
namespace {

using geom::NurbsSurface;
using geom::Vec2;
using geom::Vec3;

// A wavy bicubic sheet over [0, 1]^2 with 5 x 5 spans.
NurbsSurface wavy_sheet() {
  const int n = 8;
  std::vector<double> knots{0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1};
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = i / (n - 1.0), y = j / (n - 1.0);
      points.emplace_back(x, y, 0.15 * std::sin(3 * x) * std::cos(2 * y));
    }
  }
  return NurbsSurface(3, 3, knots, knots, n, n, points);
}

// A rational biquadratic piece: the side of a NURBS cylinder.
NurbsSurface cylinder_side() { return make_cylinder(1.0, 2.0).patches().front().surface; }

// Three levels, two rectangles on level 1, one touching the domain's side; level 2 touching its
// parent's side and a sibling; level 3 inside.
struct Hierarchy {
  HierarchicalSurface hss;
  std::vector<int> patches;
};

Hierarchy three_levels(const NurbsSurface& base) {
  HierarchicalSurface h(base);
  const double u0 = base.first_u(), du = base.last_u() - u0;
  const double v0 = base.first_v(), dv = base.last_v() - v0;
  auto at = [&](double a, double b, double c, double d) {
    return ParameterRect{u0 + a * du, u0 + b * du, v0 + c * dv, v0 + d * dv};
  };
  std::vector<int> p{0};
  p.push_back(h.refine(0, at(0.15, 0.65, 0.2, 0.7)));
  p.push_back(h.refine(0, at(0.7, 1.0, 0.1, 0.5)));
  p.push_back(h.refine(p[1], at(0.15, 0.35, 0.3, 0.55)));
  p.push_back(h.refine(p[1], at(0.35, 0.5, 0.3, 0.45)));
  p.push_back(h.refine(p[3], at(0.2, 0.3, 0.35, 0.45)));
  return {std::move(h), p};
}

// Every movable point of every patch moved, level by level (weights too when `weights`).
void edit_everything(HierarchicalSurface& h, bool weights, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (int p = 0; p < h.patch_count(); ++p) {
    const ControlRange m = h.movable(p);
    for (int i = m.i0; i < m.i1; ++i) {
      for (int j = m.j0; j < m.j1; ++j) {
        h.move_control_point(p, i, j, Vec3(d(rng), d(rng), d(rng)));
        if (weights) h.set_weight(p, i, j, h.surface(p).weight(i, j) * (1.0 + 4.0 * std::abs(d(rng))));
      }
    }
  }
}

double max_deviation_from(const HierarchicalSurface& h, const NurbsSurface& base, int n) {
  double worst = 0.0;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      const double u = base.first_u() + (base.last_u() - base.first_u()) * a / n;
      const double v = base.first_v() + (base.last_v() - base.first_v()) * b / n;
      worst = std::max(worst, (h.evaluate(u, v) - base.evaluate(u, v)).norm());
    }
  }
  return worst;
}

TEST(Hss, RefinementWithoutEditsLeavesTheSurfaceUnchanged) {
  for (const NurbsSurface& base : {wavy_sheet(), cylinder_side()}) {
    const Hierarchy h = three_levels(base);
    EXPECT_EQ(h.hss.depth(), 3);
    EXPECT_LE(max_deviation_from(h.hss, base, 200), 1e-13);
    // Each level on its own reproduces the base on its whole rectangle, not only where it shows.
    for (int p : h.patches) {
      const ParameterRect& r = h.hss.rect(p);
      for (int k = 0; k <= 20; ++k) {
        const double u = r.u0 + r.width() * k / 20, v = r.v0 + r.height() * ((k * 7) % 21) / 20;
        EXPECT_LE((h.hss.surface(p).evaluate(u, v) - base.evaluate(u, v)).norm(), 1e-13) << "patch " << p;
      }
    }
  }
}

double largest_jump(const TrimmedLevels& t, int order) { return largest_derivative_jump(t, order); }

TEST(Hss, EditsKeepTheOriginalContinuityAcrossEveryLevelBoundary) {
  struct Case {
    NurbsSurface base;
    bool weights;
  };
  for (const Case& c : {Case{wavy_sheet(), false}, Case{wavy_sheet(), true}, Case{cylinder_side(), true}}) {
    Hierarchy h = three_levels(c.base);
    edit_everything(h.hss, c.weights, 7);
    const TrimmedLevels t = trimmed_levels(h.hss);
    const int degree = std::min(c.base.degree_u(), c.base.degree_v());
    // C^(degree - 1): derivatives up to degree - 1 agree (scaled by the derivative sizes, which
    // grow by the refinement's span ratio per order).
    for (int order = 0; order < degree; ++order) {
      EXPECT_LE(largest_jump(t, order), 1e-9 * std::pow(50.0, order)) << "order " << order;
    }
    // The degree-th derivative does jump: the edits did change the surface near every boundary.
    EXPECT_GT(largest_jump(t, degree), 1e-3);
    EXPECT_GT(max_deviation_from(h.hss, c.base, 50), 1e-3);
  }
}

TEST(Hss, RegionsCoverTheDomainExactlyOnce) {
  for (const NurbsSurface& base : {wavy_sheet(), cylinder_side()}) {
    const Hierarchy h = three_levels(base);
    const TrimmedLevels t = trimmed_levels(h.hss);
    EXPECT_EQ(t.shell.patches().size(), h.patches.size());
    double area = 0.0;
    for (const TrimmedPatch& p : t.shell.patches()) area += p.region.area();
    EXPECT_NEAR(area, h.hss.rect(0).area(), 1e-12 * h.hss.rect(0).area());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ru(base.first_u(), base.last_u()), rv(base.first_v(), base.last_v());
    for (int k = 0; k < 2000; ++k) {
      const Vec2 uv(ru(rng), rv(rng));
      int in = 0, on = 0;
      for (const TrimmedPatch& p : t.shell.patches()) {
        const Containment c = p.region.classify(uv, 1e-12);
        in += c == Containment::kIn;
        on += c == Containment::kOn;
      }
      EXPECT_TRUE(in == 1 || (in == 0 && on >= 2)) << uv.transpose();
      // The face holding the point shows the finest patch there.
      for (std::size_t f = 0; f < t.shell.patches().size(); ++f) {
        if (t.shell.patch(static_cast<int>(f)).region.classify(uv, 1e-12) == Containment::kIn) {
          EXPECT_EQ(t.patch_of_face[f], h.hss.patch_at(uv.x(), uv.y()));
        }
      }
    }
  }
}

TEST(Hss, TheShellIsLinkedAndOpenOnlyAlongTheDomainsSides) {
  Hierarchy h = three_levels(wavy_sheet());
  edit_everything(h.hss, true, 11);
  const TrimmedLevels t = trimmed_levels(h.hss);
  int free_edges = 0;
  for (const Defect& d : check(t.shell)) {
    EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << d.message;
    ++free_edges;
  }
  // The base domain's four sides, cut where level 1's second rectangle touches the side u = 1.
  EXPECT_EQ(free_edges, 6);
  // Without edits, the shell has the base surface's area.
  const Hierarchy plain = three_levels(wavy_sheet());
  double area = 0.0;
  const TrimmedLevels plain_levels = trimmed_levels(plain.hss);
  for (const TrimmedPatch& p : plain_levels.shell.patches()) area += patch_area(p);
  const TrimmedPatch whole{.surface = wavy_sheet(), .region = trimmed_levels(HierarchicalSurface(wavy_sheet())).shell.patch(0).region,
                           .reversed = false};
  EXPECT_NEAR(area, patch_area(whole), 1e-10 * area);
}

TEST(Hss, EditingAParentCarriesItsChildren) {
  Hierarchy h = three_levels(wavy_sheet());
  const int child = h.patches[5];  // level 3, inside patch 3 inside patch 1
  const ControlRange m = h.hss.movable(child);
  h.hss.move_control_point(child, m.i0, m.j0, Vec3(0, 0, 0.2));
  const Vec3 own = h.hss.surface(child).control_point(m.i0, m.j0);
  // Lift every movable point of level 1's first patch: the detail rides along.
  const ControlRange pm = h.hss.movable(h.patches[1]);
  for (int i = pm.i0; i < pm.i1; ++i) {
    for (int j = pm.j0; j < pm.j1; ++j) h.hss.move_control_point(h.patches[1], i, j, Vec3(0, 0, 0.1));
  }
  const Vec3 moved = h.hss.surface(child).control_point(m.i0, m.j0);
  EXPECT_GT(moved.z() - own.z(), 0.05);
  const TrimmedLevels t = trimmed_levels(h.hss);
  EXPECT_LE(largest_jump(t, 0), 1e-12);
  EXPECT_LE(largest_jump(t, 1), 1e-9 * 50);
  EXPECT_LE(largest_jump(t, 2), 1e-9 * 2500);
}

TEST(Hss, BadRefinementsAndEditsAreRefusedAndChangeNothing) {
  Hierarchy h = three_levels(wavy_sheet());
  const int p1 = h.patches[1];
  auto refused = [&](auto&& f, const std::string& words) {
    try {
      f();
      ADD_FAILURE() << "accepted; expected an error with: " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused([&] { h.hss.refine(p1, {0.5, 0.7, 0.3, 0.4}); }, "leaves patch 1");
  refused([&] { h.hss.refine(p1, {0.3, 0.4, 0.3, 0.4}); }, "overlaps patch 3");
  refused([&] { h.hss.refine(0, {0.2, 0.2, 0.8, 0.9}); }, "empty");
  refused([&] { h.hss.refine(0, {0.8, 0.9, 0.8, std::nan("")}); }, "not finite");
  refused([&] { h.hss.refine(0, {0.8, 0.9, 0.8, 0.9}, {1, 1}); }, "fixed frame");
  refused([&] { h.hss.refine(9, {0.8, 0.9, 0.8, 0.9}); }, "no patch 9");
  const NurbsSurface before = h.hss.surface(p1);
  const ControlRange m = h.hss.movable(p1);
  EXPECT_EQ(m.i0, 3);
  EXPECT_EQ(m.i1, h.hss.surface(p1).count_u() - 3);
  refused([&] { h.hss.move_control_point(p1, m.i0 - 1, m.j0, Vec3(0, 0, 1)); }, "fixed frame");
  refused([&] { h.hss.move_control_point(p1, m.i0, m.j1, Vec3(0, 0, 1)); }, "fixed frame");
  refused([&] { h.hss.move_control_point(p1, 99, 0, Vec3(0, 0, 1)); }, "no point (99, 0)");
  refused([&] { h.hss.set_weight(p1, m.i0, m.j0, 0.0); }, "not positive");
  refused([&] { h.hss.set_control_point(p1, m.i0, m.j0, Vec3(0, 0, INFINITY)); }, "not finite");
  EXPECT_EQ(h.hss.surface(p1).homogeneous_points(), before.homogeneous_points());
  EXPECT_EQ(h.hss.patch_count(), 6);
  // The base surface has no frame: its corner point moves.
  h.hss.move_control_point(0, 0, 0, Vec3(0, 0, 0.1));
  EXPECT_NEAR(h.hss.evaluate(0, 0).z(), 0.1, 1e-15);
}

TEST(Hss, NearlyEqualSidesAreSnappedTogether) {
  HierarchicalSurface h(wavy_sheet());
  const int a = h.refine(0, {0.1, 0.3, 0.1, 0.5});
  const int b = h.refine(0, {0.1 + 0.2, 0.6, 0.1, 0.5});  // 0.30000000000000004
  EXPECT_EQ(h.rect(b).u0, h.rect(a).u1);
  const TrimmedLevels t = trimmed_levels(h);
  for (const Defect& d : check(t.shell)) EXPECT_EQ(d.kind, DefectKind::kUnmatchedEdge) << d.message;
  double area = 0.0;
  for (const TrimmedPatch& p : t.shell.patches()) area += p.region.area();
  EXPECT_NEAR(area, 1.0, 1e-14);
}

TEST(RectilinearBoundaries, AnnulusAndCheckerboard) {
  // 3 x 3 cells, label 1 in the middle: label 0 has an outer loop and a hole.
  std::vector<int> ring(9, 0);
  ring[4] = 1;
  const auto loops = boundary_loops(3, 3, ring, 2);
  ASSERT_EQ(loops[0].size(), 2u);
  ASSERT_EQ(loops[1].size(), 1u);
  EXPECT_EQ(loops[1][0].size(), 4u);
  for (const BoundaryRun& r : loops[1][0]) EXPECT_EQ(r.beyond, 0);
  int outside = 0;
  for (const BoundaryLoop& l : loops[0]) {
    for (const BoundaryRun& r : l) outside += r.beyond == -1;
  }
  EXPECT_EQ(outside, 4);
  // Checkerboard: label 0's two cells touch at a corner and stay two loops of four runs.
  const auto board = boundary_loops(2, 2, {0, 1, 1, 0}, 2);
  ASSERT_EQ(board[0].size(), 2u);
  for (const BoundaryLoop& l : board[0]) EXPECT_EQ(l.size(), 4u);
  EXPECT_THROW(boundary_loops(2, 2, {0, 1, 2, 0}, 2), Error);
}

}  // namespace
}  // namespace brep::hss
