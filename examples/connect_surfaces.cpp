// Smooth connection of two trimmed NURBS surfaces (connect/), the smooth-connection seed's
// first and last test cases: two free-form faces with concave holes connected with tension
// w = 0.5, by the method and by Filip's Hermite blending on the same connection curves. Run:
//   connect_surfaces out/
// It prints both connections' quality and writes the two faces (out/connect_lower.btx,
// out/connect_upper.btx), the connected shell out/connect_method.step (with OCCT) and .btx, and
// zebra pictures out/connect_method_zebra.png and out/connect_hermite_zebra.png.

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/text_format.hpp"
#include "brep/user_trimming.hpp"
#include "connect/connect.hpp"
#include "examples/zebra_picture.hpp"
#if BREP_WITH_OCCT
#include "io_step/export.hpp"
#endif

using namespace brep;
using geom::Vec2;
using geom::Vec3;

namespace {

// A bicubic sheet over [-2, 2]^2, bent and lifted.
geom::NurbsSurface sheet(double height, double bend, double twist) {
  const int n = 7;
  std::vector<double> knots{-2, -2, -2, -2, -1, 0, 1, 2, 2, 2, 2};
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -2 + 4.0 * i / (n - 1), y = -2 + 4.0 * j / (n - 1);
      points.emplace_back(x, y, height + bend * (x * x - 0.5 * y * y) / 4 + twist * x * y / 4);
    }
  }
  return geom::NurbsSurface(3, 3, knots, knots, n, n, points);
}

// A bean: a closed spline through points that make a concave dent on one side.
geom::NurbsCurve2 bean(const Vec2& c, double r) {
  std::vector<Vec2> p;
  for (int k = 0; k < 10; ++k) {
    const double a = 2 * std::numbers::pi * k / 10;
    const double dent = (k == 2 || k == 3) ? 0.55 : 1.0;
    p.push_back(c + r * dent * Vec2(1.3 * std::cos(a), std::sin(a)));
  }
  return closed_spline(p);
}

TrimmedPatch face(const geom::NurbsSurface& s, const Vec2& c, double r, bool reversed) {
  const std::vector<Vec2> frame{{-1.95, -1.95}, {1.95, -1.95}, {1.95, 1.95}, {-1.95, 1.95}};
  TrimmedPatch p = trim_surface(s, {{closed_polygon(frame), TrimRole::kIsland}, {bean(c, r), TrimRole::kLake}}, 1e-9);
  p.reversed = reversed;
  return p;
}

void report(const std::string& name, const connect::Connection& c) {
  const connect::ConnectionQuality& q = c.quality;
  fmt::print("{:<8} {:>5} {:>10.3g} {:>12.3g} {:>12.3g} {:>12.3g} {:>14.9g}\n", name, c.net.pieces(), q.g0_max,
             q.g1_constraint_degrees, q.g1_max_degrees, q.interior_c1, q.energy);
}


}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: connect_surfaces OUT_DIR\n"
                 "Connects two free-form faces with concave holes by the smooth-connection method and by Hermite\n"
                 "blending; prints their quality, writes OUT_DIR/connect_method.btx, .step (with OCCT) and zebra PNGs.\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    const TrimmedPatch a = face(sheet(0.0, 0.25, 0.1), Vec2(0.0, 0.1), 0.8, false);
    const TrimmedPatch b = face(sheet(2.5, -0.2, -0.15), Vec2(0.2, -0.1), 0.6, true);
    // The two faces as files too: `brep connect` takes them (examples/data has them).
    for (const auto& [name, patch] : {std::pair{"/connect_lower.btx", &a}, std::pair{"/connect_upper.btx", &b}}) {
      Model m;
      m.open_shells.push_back(single_face_shell(*patch, m.tolerance));
      save_text(dir + name, m);
    }
    const connect::BaseFace ba = connect::base_face(a, 1, 8, "lower face");
    const connect::BaseFace bb = connect::base_face(b, 1, 8, "upper face");
    fmt::print("{:<8} {:>5} {:>10} {:>12} {:>12} {:>12} {:>14}\n", "method", "blends", "G0 max", "G1 at pts", "G1 max",
               "C1 inside", "energy");
    for (const bool hermite : {false, true}) {
      connect::ConnectOptions o;
      o.tension = {0.5, 0.5};
      o.method = hermite ? connect::BlendMethod::kHermite : connect::BlendMethod::kOptimized;
      const connect::Connection c = connect::connect_faces(ba, bb, o);
      report(hermite ? "hermite" : "method", c);
      if (!c.warning.empty()) fmt::print("warning: {}\n", c.warning);
      Model m;
      m.tolerance = 1e-6;
      m.open_shells.push_back(connect::connection_shell(c, a, 1, b, 1, m.tolerance));
      const std::string stem = dir + (hermite ? "/connect_hermite" : "/connect_method");
      if (!hermite) {
        save_text(stem + ".btx", m);
#if BREP_WITH_OCCT
        io::export_model(stem + ".step", m);
#endif
      }
      examples::write_zebra_png(m, stem + "_zebra.png", Vec3(-0.5, 0.9, -0.6));
    }
    fmt::print("wrote {}/connect_method.btx{}, connect_method_zebra.png, connect_hermite_zebra.png\n", dir,
               BREP_WITH_OCCT ? ", connect_method.step" : "");
  } catch (const Error& e) {
    std::cerr << "connect_surfaces: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
