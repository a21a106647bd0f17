// NURBS surfaces and curves from arbitrary degrees, knot vectors, weights and points (knot
// vectors that break the rules, NaN, huge coordinates, zero weights): a brep::Error, or an
// entity that evaluates, splits and breaks into Bezier pieces without undefined behaviour.
#include <vector>

#include "base/error.hpp"
#include "fuzz/fuzz_input.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"
#include "geom/splitting.hpp"

using brep::fuzz::FuzzInput;
using brep::geom::Vec2;
using brep::geom::Vec3;

namespace {

std::vector<double> knots(FuzzInput& in, int count) {
  std::vector<double> k;
  const bool raw = in.byte() < 32;  // mostly sorted, sometimes anything
  double at = 0.0;
  for (int i = 0; i < count; ++i) {
    if (raw) {
      k.push_back(in.number());
    } else {
      at += in.small(0, 3) * 0.25;
      k.push_back(at);
    }
  }
  return k;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  try {
    const int p = in.small(0, 5), q = in.small(0, 5);
    const int nu = in.small(1, 9), nv = in.small(1, 9);
    const std::vector<double> ku = knots(in, nu + p + 1 + in.small(-1, 1));
    const std::vector<double> kv = knots(in, nv + q + 1);
    std::vector<Vec3> points;
    std::vector<double> weights;
    const bool raw = in.byte() < 16;
    for (int i = 0; i < nu * nv; ++i) {
      points.emplace_back(raw ? in.number() : in.in(-10, 10), in.in(-10, 10), in.in(-10, 10));
      weights.push_back(raw ? in.number() : in.in(0.01, 4));
    }
    const brep::geom::NurbsSurface s(p, q, ku, kv, nu, nv, points, weights);
    const double u = s.first_u() + (s.last_u() - s.first_u()) * in.in(0, 1);
    const double v = s.first_v() + (s.last_v() - s.first_v()) * in.in(0, 1);
    (void)s.evaluate_d2(u, v);
    (void)s.normal(u, v);
    (void)brep::geom::bezier_patches(s);
    if (u > s.first_u() && u < s.last_u()) (void)brep::geom::split(s, brep::geom::Direction::kU, u);
    std::vector<Vec2> poles;
    for (int i = 0; i < nu; ++i) poles.emplace_back(in.in(-1, 1), in.in(-1, 1));
    const brep::geom::NurbsCurve2 c(p, ku, poles);
    (void)brep::geom::bezier_segments(c);
    (void)c.derivative(c.first_param() + (c.last_param() - c.first_param()) * in.in(0, 1), 2);
  } catch (const brep::Error&) {
  }
  return 0;
}
