// Tessellation of solids: watertight and oriented, within the chord tolerance of the exact
// surfaces, volumes within the bound the tolerance implies, and counts that grow as it shrinks.
#include <cmath>
#include <functional>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "base/error.hpp"
#include "boolean/boolean.hpp"
#include "brep/mass_properties.hpp"
#include "brep/primitives.hpp"
#include "tess/deviation.hpp"
#include "tess/tessellate.hpp"

namespace brep::tess {
namespace {

struct Case {
  std::string name;
  std::function<Solid()> make;
};

std::vector<Case> primitives() {
  return {
      {"box", [] { return make_box({1, 2, 3}); }},
      {"sphere", [] { return make_sphere(1.0); }},
      {"cylinder", [] { return make_cylinder(1.0, 2.0); }},
      {"cone", [] { return make_cone(1.0, 0.5, 2.0); }},
      {"apex_cone", [] { return make_cone(1.0, 0.0, 1.5); }},
      {"torus", [] { return make_torus(2.0, 0.5); }},
      {"blob", [] { return make_blob(1.0, 0.3, 7); }},
      {"tilted_cylinder", [] { return make_cylinder(0.3, 5.0, Placement{{1, 2, 3}, geom::Vec3(1, 1, 1).normalized(), geom::Vec3(1, -1, 0).normalized()}); }},
  };
}

// The checks every mesh of a closed solid must pass at chord tolerance `tol`.
void expect_watertight_and_close(const Solid& solid, const Mesh& mesh, double tol, const std::string& what) {
  const MeshTopology top = topology(mesh);
  EXPECT_TRUE(top.closed()) << what << ": " << top.boundary_edges << " boundary, " << top.non_manifold_edges << " non-manifold edges";
  EXPECT_TRUE(top.oriented()) << what << ": " << top.misoriented_edges << " misoriented edges";
  EXPECT_EQ(top.degenerate_triangles, 0) << what;
  std::vector<const geom::NurbsSurface*> faces;
  for (const TrimmedPatch& p : solid.patches()) faces.push_back(&p.surface);
  const Deviation d = deviation(mesh, faces);
  // The refinement tests four points per triangle; the measure samples seven.
  EXPECT_LE(d.max, 1.05 * tol) << what;
  // Every point of the mesh is within tol of the surface, so the volumes differ by at most
  // tol times the area (to first order); the mesh of a convex face lies inside it.
  const MassProperties exact = mass_properties(solid);
  EXPECT_LE(std::abs(volume(mesh) - exact.volume), 1.05 * tol * exact.area) << what;
  for (const FaceVertex& fv : mesh.face_vertices) {
    ASSERT_NEAR(fv.normal.norm(), 1.0, 1e-9) << what;
  }
}

TEST(Tessellate, PrimitivesAreWatertightAndWithinTolerance) {
  for (const Case& c : primitives()) {
    const Solid solid = c.make();
    for (double tol : {1e-2, 1e-3}) {
      TessOptions options;
      options.chord_tolerance = tol;
      const Mesh mesh = tessellate(solid, options);
      expect_watertight_and_close(solid, mesh, tol, fmt::format("{} at {}", c.name, tol));
    }
  }
}

TEST(Tessellate, TriangleCountsGrowAsTheToleranceShrinks) {
  for (const Case& c : primitives()) {
    if (c.name == "box") continue;
    const Solid solid = c.make();
    TessOptions coarse, fine;
    coarse.chord_tolerance = 1e-2;
    fine.chord_tolerance = 1e-4;
    // Loosen the angle so that the chord alone drives the counts.
    coarse.angle_tolerance = fine.angle_tolerance = 1.0;
    const int n_coarse = tessellate(solid, coarse).triangle_count();
    const int n_fine = tessellate(solid, fine).triangle_count();
    // Sag ~ h^2: a hundredth of the tolerance is ten times finer spacing; curved in both
    // directions that is up to a hundred times the triangles, in one direction ten.
    EXPECT_GT(n_fine, 5 * n_coarse) << c.name << ": " << n_coarse << " -> " << n_fine;
    EXPECT_LT(n_fine, 200 * n_coarse) << c.name << ": " << n_coarse << " -> " << n_fine;
  }
}

TEST(Tessellate, ABoxIsTwelveTriangles) {
  const Mesh mesh = tessellate(make_box({1, 2, 3}), TessOptions{});
  EXPECT_EQ(mesh.triangle_count(), 12);
  EXPECT_EQ(mesh.vertex_count(), 8);
  EXPECT_NEAR(volume(mesh), 6.0, 1e-14);
  EXPECT_NEAR(area(mesh), 22.0, 1e-14);
}

TEST(Tessellate, TheAngleToleranceBoundsTheNormalsOfEveryTriangle) {
  TessOptions options;
  options.chord_tolerance = 0.05;  // loose (sag allows 0.6 rad on the unit sphere): the angle decides
  options.angle_tolerance = 0.1;
  for (const Case& c : primitives()) {
    // Around an apex the normal turns with the direction at every scale: no finite mesh
    // meets an angle tolerance there.
    if (c.name == "apex_cone") continue;
    const Solid solid = c.make();
    const Mesh mesh = tessellate(solid, options);
    // Poles have only limit normals, which may depend on the way in.
    auto singular = [&](const FaceVertex& fv) {
      const geom::SurfaceD1 d = solid.patch(fv.face).surface.evaluate_d1(fv.uv.x(), fv.uv.y());
      const double scale = std::max(d.du.norm(), d.dv.norm());
      return d.du.cross(d.dv).norm() <= 1e-8 * scale * scale;
    };
    // The blob's poles are only continuous, not smooth: near them the normal depends on the
    // way in, so the corners of triangles close to a pole are not compared.
    std::vector<geom::Vec3> poles;
    for (const FaceVertex& fv : mesh.face_vertices) {
      if (singular(fv)) poles.push_back(mesh.positions[static_cast<std::size_t>(fv.position)]);
    }
    auto near_pole = [&](const FaceVertex& fv) {
      for (const geom::Vec3& p : poles) {
        if ((mesh.positions[static_cast<std::size_t>(fv.position)] - p).norm() < 0.1) return true;
      }
      return false;
    };
    int worse = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& v = mesh.triangles[t];
      const geom::Vec3 cross = (mesh.positions[v[1]] - mesh.positions[v[0]]).cross(mesh.positions[v[2]] - mesh.positions[v[0]]);
      const geom::Vec3 n = cross.normalized();
      double longest = 0.0;
      for (int i = 0; i < 3; ++i) longest = std::max(longest, (mesh.positions[v[static_cast<std::size_t>(i)]] - mesh.positions[v[static_cast<std::size_t>((i + 1) % 3)]]).norm());
      const double height = cross.norm() / longest;
      const auto& corners = mesh.triangle_corners[t];
      for (int i = 0; i < 3; ++i) {
        const FaceVertex& fa = mesh.face_vertices[static_cast<std::size_t>(corners[static_cast<std::size_t>(i)])];
        const FaceVertex& fb = mesh.face_vertices[static_cast<std::size_t>(corners[static_cast<std::size_t>((i + 1) % 3)])];
        const geom::Vec3& a = fa.normal;
        // Corners closer than a tenth of the chord tolerance are not refined apart (TessOptions).
        const double apart = (mesh.positions[static_cast<std::size_t>(fa.position)] - mesh.positions[static_cast<std::size_t>(fb.position)]).norm();
        if (!near_pole(fa) && !near_pole(fb) && apart >= 0.1 * options.chord_tolerance) {
          EXPECT_GE(a.dot(fb.normal), std::cos(0.1) - 1e-12) << c.name << " triangle " << t;
        }
        // The facet itself faces the way its corners do (no folds), unless it is thinner than
        // the size floor (a sliver's facet normal is noise).
        if (n.dot(a) < 0.0 && !near_pole(fa) && height >= 0.1 * options.chord_tolerance) ++worse;
      }
    }
    EXPECT_EQ(worse, 0) << c.name;
  }
}

TEST(Tessellate, BooleanResultsAreWatertight) {
  using boolean::Operation;
  const Solid c1 = make_cylinder(1.0, 4.0, Placement{{0, 0, -2}});
  const Solid c2 = make_cylinder(1.0, 4.0, Placement{{-2, 0, 0}, {1, 0, 0}, {0, 0, 1}});
  const Solid box = make_box({2, 2, 2});
  const Solid sphere = make_sphere(0.8, Placement{{1, 1, 2}});
  const Solid drill = make_cylinder(0.4, 4.0, Placement{{0.7, 1.1, -1}});
  struct Input {
    std::string name;
    Operation op;
    const Solid *a, *b;
  };
  for (const Input& in : {Input{"bicylinder", Operation::kIntersection, &c1, &c2}, Input{"cross", Operation::kUnion, &c1, &c2},
                          Input{"box with a dome", Operation::kUnion, &box, &sphere},
                          Input{"box with a dent", Operation::kDifference, &box, &sphere},
                          Input{"drilled box", Operation::kDifference, &box, &drill}}) {
    const Model result = boolean::combine(in.op, *in.a, *in.b);
    ASSERT_EQ(result.solids.size(), 1u) << in.name;
    TessOptions options;
    options.chord_tolerance = 2e-3;
    const Mesh mesh = tessellate(result.solids[0], options);
    expect_watertight_and_close(result.solids[0], mesh, options.chord_tolerance, in.name);
  }
}

TEST(Tessellate, ModelMeshesNumberFacesAcrossSolids) {
  Model model;
  model.solids.push_back(make_box({1, 1, 1}));
  model.solids.push_back(make_sphere(0.5, Placement{{3, 0, 0}}));
  const Mesh mesh = tessellate(model, TessOptions{});
  ASSERT_EQ(mesh.face_solids.size(), 7u);
  EXPECT_EQ(mesh.face_solids[0], 0);
  EXPECT_EQ(mesh.face_solids[6], 1);
  EXPECT_TRUE(topology(mesh).closed());
  const double exact = 1.0 + 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_NEAR(volume(mesh), exact, 1e-3 * 4.0 * exact);
  const Deviation d = deviation(mesh, face_surfaces(model));
  EXPECT_LE(d.max, 1.05 * chord_tolerance_for(model, TessOptions{}));
}

TEST(Tessellate, TheSameMeshWhateverTheThreads) {
  const Solid solid = boolean::combine(boolean::Operation::kDifference, make_box({2, 2, 2}),
                                       make_sphere(0.8, Placement{{1, 1, 2}})).solids.at(0);
  TessOptions one, all;
  one.threads = 1;
  all.threads = 0;
  const Mesh a = tessellate(solid, one);
  const Mesh b = tessellate(solid, all);
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]);
}

TEST(Tessellate, BadOptionsAreRefused) {
  TessOptions options;
  options.angle_tolerance = 0.0;
  EXPECT_THROW(tessellate(make_sphere(1.0), options), Error);
  options.angle_tolerance = 4.0;
  EXPECT_THROW(tessellate(make_sphere(1.0), options), Error);
}

TEST(Tessellate, TheVertexLimitStopsRefinementAndSaysSo) {
  TessOptions options;
  options.chord_tolerance = 1e-6;
  options.max_face_vertices = 5000;
  TessStats stats;
  const Mesh mesh = tessellate(make_sphere(1.0), options, &stats);
  EXPECT_EQ(stats.faces_at_vertex_limit, 1);
  EXPECT_LE(mesh.vertex_count(), 5000);
  EXPECT_TRUE(topology(mesh).closed());
}

}  // namespace
}  // namespace brep::tess
