// The engine's NURBS evaluation against OCCT's Geom_BSplineCurve, Geom2d_BSplineCurve and
// Geom_BSplineSurface on random rational entities of degrees 1-5 with multiple interior knots.
#include <gtest/gtest.h>

#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Ellipse.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax22d.hxx>
#include <gp_Trsf.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>

#include "io_step/occt_geometry.hpp"
#include "tests/support/random_nurbs.hpp"
#include "tests/support/shape_compare.hpp"

namespace brep {
namespace {

using geom::Vec2;
using geom::Vec3;

Vec3 v3(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 v3(const gp_Vec& p) { return {p.X(), p.Y(), p.Z()}; }
Vec2 v2(const gp_Pnt2d& p) { return {p.X(), p.Y()}; }
Vec2 v2(const gp_Vec2d& p) { return {p.X(), p.Y()}; }

// 1e-12 relative to the control net's size; derivatives also relative to their own size,
// which grows with 1/(knot span)^k.
constexpr double kAgree = 1e-12;

class CurveOracle : public ::testing::TestWithParam<int> {};

TEST_P(CurveOracle, ValuesAndThreeDerivativesAgreeWithOcct3d) {
  const int degree = GetParam();
  for (int trial = 0; trial < 8; ++trial) {
    test::Rng rng(static_cast<unsigned>(degree * 100 + trial));
    const auto c = test::random_curve<3>(rng, degree, degree + 3 + trial, trial % 4 != 3, 3);
    const Handle(Geom_BSplineCurve) o = io::to_occt(c);
    const double size = test::net_size(c);
    for (int s = 0; s <= 400; ++s) {
      const double u = static_cast<double>(s) / 400.0;
      gp_Pnt p;
      gp_Vec d1, d2, d3;
      o->D3(u, p, d1, d2, d3);
      Vec3 d[4];
      c.derivatives(u, 3, d);
      EXPECT_LE((d[0] - v3(p)).norm(), kAgree * size) << "u " << u;
      EXPECT_LE((d[1] - v3(d1)).norm(), kAgree * (size + d1.Magnitude())) << "u " << u;
      EXPECT_LE((d[2] - v3(d2)).norm(), kAgree * (size + d2.Magnitude())) << "u " << u;
      EXPECT_LE((d[3] - v3(d3)).norm(), kAgree * (size + d3.Magnitude())) << "u " << u;
    }
  }
}

TEST_P(CurveOracle, ValuesAndThreeDerivativesAgreeWithOcct2d) {
  const int degree = GetParam();
  for (int trial = 0; trial < 8; ++trial) {
    test::Rng rng(static_cast<unsigned>(degree * 1000 + trial));
    const auto c = test::random_curve<2>(rng, degree, degree + 4 + trial, trial % 3 != 2, 3);
    const Handle(Geom2d_BSplineCurve) o = io::to_occt(c);
    const double size = test::net_size(c);
    for (int s = 0; s <= 400; ++s) {
      const double u = static_cast<double>(s) / 400.0;
      gp_Pnt2d p;
      gp_Vec2d d1, d2, d3;
      o->D3(u, p, d1, d2, d3);
      Vec2 d[4];
      c.derivatives(u, 3, d);
      EXPECT_LE((d[0] - v2(p)).norm(), kAgree * size);
      EXPECT_LE((d[1] - v2(d1)).norm(), kAgree * (size + d1.Magnitude()));
      EXPECT_LE((d[2] - v2(d2)).norm(), kAgree * (size + d2.Magnitude()));
      EXPECT_LE((d[3] - v2(d3)).norm(), kAgree * (size + d3.Magnitude()));
    }
  }
}

TEST_P(CurveOracle, PeriodicCurvesMatchOcctsPeriodicEvaluation) {
  const int degree = GetParam();
  // Every multiplicity of the first (and so the last) knot: OCCT's pole numbering depends on it.
  for (int first_mult = 1; first_mult <= std::min(degree, 3); ++first_mult) {
    test::Rng rng(static_cast<unsigned>(degree * 10 + first_mult));
    std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2), gap(0.2, 1.0);
    const int n = degree + 4;
    TColgp_Array1OfPnt poles(1, n);
    TColStd_Array1OfReal weights(1, n);
    for (int i = 1; i <= n; ++i) {
      poles.SetValue(i, gp_Pnt(coord(rng), coord(rng), coord(rng)));
      weights.SetValue(i, weight(rng));
    }
    const int nk = n - first_mult + 2;
    TColStd_Array1OfReal knots(1, nk);
    TColStd_Array1OfInteger mults(1, nk);
    double t = 0.0;
    for (int i = 1; i <= nk; ++i) {
      knots.SetValue(i, t);
      mults.SetValue(i, i == 1 || i == nk ? first_mult : 1);
      t += gap(rng);
    }
    const Handle(Geom_BSplineCurve) o = new Geom_BSplineCurve(poles, weights, knots, mults, degree, true);
    ASSERT_TRUE(o->IsPeriodic());
    const geom::NurbsCurve3 c = io::from_occt(*o);
    EXPECT_DOUBLE_EQ(c.first_param(), o->FirstParameter());
    EXPECT_DOUBLE_EQ(c.last_param(), o->LastParameter());
    for (int s = 0; s <= 500; ++s) {
      const double u = c.first_param() + (c.last_param() - c.first_param()) * s / 500.0;
      EXPECT_LE((c.evaluate(u) - v3(o->Value(u))).norm(), 1e-13 * 4) << "u " << u << " first mult " << first_mult;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees1To5, CurveOracle, ::testing::Range(1, 6));

class SurfaceOracle : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(SurfaceOracle, ValuesAndSecondDerivativesAgreeWithOcct) {
  const auto [pu, pv] = GetParam();
  for (int trial = 0; trial < 3; ++trial) {
    test::Rng rng(static_cast<unsigned>(pu * 100 + pv * 10 + trial));
    const geom::NurbsSurface s = test::random_surface(rng, pu, pv, pu + 3 + trial, pv + 4, trial != 2, 3);
    const Handle(Geom_BSplineSurface) o = io::to_occt(s);
    const double size = test::net_size(s);
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        const double u = i / 40.0, v = j / 40.0;
        gp_Pnt p;
        gp_Vec du, dv, duu, dvv, duv;
        o->D2(u, v, p, du, dv, duu, dvv, duv);
        const geom::SurfaceD2 d = s.evaluate_d2(u, v);
        EXPECT_LE((d.point - v3(p)).norm(), kAgree * size);
        EXPECT_LE((s.evaluate(u, v) - v3(p)).norm(), kAgree * size);
        EXPECT_LE((d.du - v3(du)).norm(), kAgree * (size + du.Magnitude()));
        EXPECT_LE((d.dv - v3(dv)).norm(), kAgree * (size + dv.Magnitude()));
        EXPECT_LE((d.duu - v3(duu)).norm(), kAgree * (size + duu.Magnitude()));
        EXPECT_LE((d.duv - v3(duv)).norm(), kAgree * (size + duv.Magnitude()));
        EXPECT_LE((d.dvv - v3(dvv)).norm(), kAgree * (size + dvv.Magnitude()));
      }
    }
    // And back: OCCT's surface converted to the engine's is the same surface.
    EXPECT_LE(test::max_surface_difference(s, io::from_occt(*o), 31), 1e-15 * size);
  }
}

// A located edge's curve is converted and then moved (io::transformed) instead of being moved
// by OCCT first: the same control points and weights, for rotations, scalings and mirrors.
TEST(CurveOracle, MovedAfterConversionAsOcctMovesItsOwn) {
  test::Rng rng(41);
  gp_Trsf turn, scale, mirror;
  turn.SetRotation(gp_Ax1(gp_Pnt(0.3, -1.0, 2.0), gp_Dir(1.0, 2.0, -0.5)), 0.7);
  turn.SetTranslationPart(gp_Vec(5.0, -3.0, 0.25));
  scale.SetScale(gp_Pnt(1.0, 1.0, 1.0), -2.5);
  mirror.SetMirror(gp_Ax2(gp_Pnt(0.0, 0.2, 0.0), gp_Dir(0.0, 1.0, 1.0)));
  for (const gp_Trsf& t : {turn, scale, mirror, turn * mirror * scale}) {
    for (bool rational : {false, true}) {
      const auto c = test::random_curve<3>(rng, 3, 9, rational, 2);
      const geom::NurbsCurve3 mine = io::transformed(c, t);
      const geom::NurbsCurve3 theirs = io::from_occt(*Handle(Geom_BSplineCurve)::DownCast(io::to_occt(c)->Transformed(t)));
      ASSERT_EQ(mine.size(), theirs.size());
      EXPECT_EQ(mine.knots(), theirs.knots());
      for (int i = 0; i < mine.size(); ++i) {
        EXPECT_LE((mine.control_point(i) - theirs.control_point(i)).norm(), 1e-14 * (1.0 + theirs.control_point(i).norm()));
        EXPECT_NEAR(mine.weight(i), theirs.weight(i), 1e-15 * theirs.weight(i));
      }
    }
  }
}

TEST(SurfaceOracle, PeriodicSurfaceMatchesOcct) {
  test::Rng rng(5);
  std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2);
  const int nu = 7, nv = 5;  // u periodic: knots 1..6 carry 2 + 5 poles
  TColgp_Array2OfPnt poles(1, nu, 1, nv);
  TColStd_Array2OfReal weights(1, nu, 1, nv);
  for (int i = 1; i <= nu; ++i) {
    for (int j = 1; j <= nv; ++j) {
      poles.SetValue(i, j, gp_Pnt(coord(rng), coord(rng), coord(rng)));
      weights.SetValue(i, j, weight(rng));
    }
  }
  TColStd_Array1OfReal ku(1, nu), kv(1, 3);
  TColStd_Array1OfInteger mu(1, nu), mv(1, 3);
  for (int i = 1; i <= nu; ++i) ku.SetValue(i, 0.7 * i), mu.SetValue(i, i == 1 || i == nu ? 2 : 1);
  kv.SetValue(1, 0.0), kv.SetValue(2, 0.4), kv.SetValue(3, 1.0);
  mv.SetValue(1, 3), mv.SetValue(2, 2), mv.SetValue(3, 3);
  const Handle(Geom_BSplineSurface) o = new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, 3, 2, true, false);
  const geom::NurbsSurface s = io::from_occt(*o);
  double u0, u1, v0, v1;
  o->Bounds(u0, u1, v0, v1);
  EXPECT_DOUBLE_EQ(s.first_u(), u0);
  EXPECT_DOUBLE_EQ(s.last_u(), u1);
  for (int i = 0; i <= 50; ++i) {
    for (int j = 0; j <= 50; ++j) {
      const double u = u0 + (u1 - u0) * i / 50.0, v = v0 + (v1 - v0) * j / 50.0;
      EXPECT_LE((s.evaluate(u, v) - v3(o->Value(u, v))).norm(), 1e-13 * 4);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, SurfaceOracle,
                         ::testing::Values(std::pair{1, 1}, std::pair{1, 3}, std::pair{2, 2}, std::pair{3, 3},
                                           std::pair{3, 5}, std::pair{5, 4}, std::pair{4, 2}));

// A conic converted exactly (rational arcs) has another parameter than its angle; fitted in
// its own parameter it agrees with OCCT's at every parameter (occ/bottle.brep's thread: an
// ellipse pcurve on a cylinder whose edge's 3D curve is a B-spline in the ellipse's angle).
TEST(ConicPcurve, FittedInItsOwnParameterAgreesWithOcctWhereTheExactConversionDoesNot) {
  const Handle(Geom2d_Ellipse) ellipse = new Geom2d_Ellipse(gp_Ax22d(gp_Pnt2d(3.1, 1.5), gp_Dir2d(2, 1)), 2.0, 0.25);
  const Handle(Geom2d_Curve) arc = new Geom2d_TrimmedCurve(ellipse, 0.0, 3.14159265358979);
  const geom::NurbsCurve2 fitted = io::fitted_from_occt(arc, 0.0, 3.14159265358979, 1e-10);
  const geom::NurbsCurve2 exact = io::trimmed_from_occt(arc, 0.0, 3.14159265358979);
  double fitted_off = 0.0, exact_off = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double t = 3.14159265358979 * k / 100;
    const gp_Pnt2d p = arc->Value(t);
    const geom::Vec2 q(p.X(), p.Y());
    fitted_off = std::max(fitted_off, (fitted.evaluate(t) - q).norm());
    exact_off = std::max(exact_off, (exact.evaluate(t) - q).norm());
  }
  EXPECT_LE(fitted_off, 1e-10);
  EXPECT_GT(exact_off, 1e-2);
  EXPECT_EQ(fitted.first_param(), 0.0);
  EXPECT_EQ(fitted.last_param(), 3.14159265358979);
}

}  // namespace
}  // namespace brep
