// The engine's own NURBS form of OCCT's cylinders, cones, spheres and tori (import's fast
// path) against OCCT's evaluation: the same points and normals at OCCT's parameters carried
// through the maps, in right- and left-handed frames, over partial, whole and several turns.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <gp_Ax3.hxx>

#include "io_step/elementary_surface.hpp"

namespace brep {
namespace {

constexpr double kPi = std::numbers::pi;

geom::Vec3 v3(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

gp_Ax3 frame(bool right_handed) {
  gp_Ax3 a(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.3, 0.4, 0.866), gp_Dir(0.8, -0.6, 0.0));
  if (!right_handed) a.YReverse();
  return a;
}

struct Case {
  const char* name;
  Handle(Geom_Surface) surface;
  double u0, u1, v0, v1;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (bool right : {true, false}) {
    const gp_Ax3 a = frame(right);
    out.push_back({"cylinder", new Geom_CylindricalSurface(a, 2.5), 0.0, 2 * kPi, -1.0, 3.0});
    out.push_back({"cylinder part", new Geom_CylindricalSurface(a, 2.5), -1.2, 0.7, 0.5, 1.0});
    out.push_back({"cone", new Geom_ConicalSurface(a, 0.4, 1.5), 0.3, 0.3 + 2 * kPi, -1.0, 2.0});
    out.push_back({"cone past its apex", new Geom_ConicalSurface(a, 0.4, 1.5), 1.0, 4.0, -9.0, -5.0});
    out.push_back({"cone, negative angle", new Geom_ConicalSurface(a, -0.3, 2.0), 0.0, 2 * kPi, 0.0, 4.0});
    out.push_back({"sphere", new Geom_SphericalSurface(a, 3.0), 0.0, 2 * kPi, -0.5 * kPi, 0.5 * kPi});
    out.push_back({"sphere cap", new Geom_SphericalSurface(a, 3.0), 0.5, 2.0, 0.2, 0.5 * kPi});
    out.push_back({"torus", new Geom_ToroidalSurface(a, 4.0, 1.0), 0.0, 2 * kPi, 0.0, 2 * kPi});
    out.push_back({"torus part", new Geom_ToroidalSurface(a, 4.0, 1.0), 2.0, 3.0, -2.5, 1.0});
    out.push_back({"apple torus, outer part", new Geom_ToroidalSurface(a, 1.0, 1.5), 0.0, 2 * kPi, -1.0, 1.0});
    // A thread's helical strip (occ/bottle.brep's lies on a cylinder from 0.12 to 12.45).
    out.push_back({"cylinder over two turns", new Geom_CylindricalSurface(a, 2.5), 0.12, 12.45, 1.27, 3.73});
    out.push_back({"torus over three turns of its tube", new Geom_ToroidalSurface(a, 4.0, 1.0), 0.5, 1.5, -1.0,
                   -1.0 + 6 * kPi});
  }
  return out;
}

TEST(ElementarySurface, PointsAndNormalsAgreeWithOcctAtTheMappedParameters) {
  for (const Case& c : cases()) {
    const std::optional<io::ElementarySurface> e = io::elementary_surface(c.surface, c.u0, c.u1, c.v0, c.v1);
    ASSERT_TRUE(e) << c.name;
    EXPECT_NEAR(e->surface.first_u(), c.u0, 1e-14) << c.name;
    EXPECT_NEAR(e->surface.last_u(), c.u1, 1e-14) << c.name;
    EXPECT_NEAR(e->surface.first_v(), c.v0, 1e-14) << c.name;
    EXPECT_NEAR(e->surface.last_v(), c.v1, 1e-14) << c.name;
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        const double u = c.u0 + (c.u1 - c.u0) * i / 40.0, v = c.v0 + (c.v1 - c.v0) * j / 40.0;
        gp_Pnt p;
        gp_Vec du, dv;
        c.surface->D1(u, v, p, du, dv);
        const double s = e->u(u), t = e->v(v);
        EXPECT_LT((e->surface.evaluate(s, t) - v3(p.XYZ())).norm(), 1e-12 * (1.0 + v3(p.XYZ()).norm()))
            << c.name << " at (" << u << ", " << v << ")";
        const geom::Vec3 n = v3(du.Crossed(dv).XYZ());
        if (n.norm() > 1e-9) {
          EXPECT_GT(e->surface.normal(s, t).dot(n.normalized()), 1.0 - 1e-9) << c.name << " at (" << u << ", " << v << ")";
        }
      }
    }
  }
}

TEST(ElementarySurface, AFaceAcrossTheAxisIsLeftToOcct) {
  const gp_Ax3 a = frame(true);
  EXPECT_FALSE(io::elementary_surface(new Geom_ConicalSurface(a, 0.4, 1.0), 0.0, 1.0, -5.0, 5.0)) << "both nappes";
  EXPECT_FALSE(io::elementary_surface(new Geom_ToroidalSurface(a, 1.0, 1.5), 0.0, 1.0, 0.0, 2 * kPi))
      << "an apple torus's whole tube crosses the axis";
  EXPECT_TRUE(io::elementary_surface(new Geom_CylindricalSurface(a, 1.0), 0.0, 2 * kPi * (1.0 + 1e-12), 0.0, 1.0))
      << "a rounding past a whole turn is a whole turn";
}

}  // namespace
}  // namespace brep
