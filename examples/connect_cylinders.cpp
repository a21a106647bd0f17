// Smooth connection along loops that run around closed faces (connect/), the smooth-connection
// seed's second and third test cases: an elliptic cylinder connected with a bent surface
// (w = 0.33), and two elliptic cylinders of different orientations connected with w = 0.1 and
// w = 1.0. Each loop runs once around its cylinder, across the seam. Run:
//   connect_cylinders out/
// It prints each connection's quality and writes the connected shells (.btx, and .step with
// OCCT), zebra pictures out/cylinder_to_sheet_zebra.png, out/cylinders_w0.1_zebra.png and
// out/cylinders_w1_zebra.png, and a tube's wall out/connect_tube.btx for `brep connect`.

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
#include "geom/extrusion.hpp"
#include "geom/interpolation.hpp"
#if BREP_WITH_OCCT
#include "io_step/export.hpp"
#endif

using namespace brep;
using geom::Vec2;
using geom::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;

// A cylinder over a closed cubic through 12 points of an ellipse (half-axes a, b) in the plane
// through `base` across `axis`, `length` along it; v over [0, 1], a cubic in 4 spans across
// so that the face can be deformed near its loop.
geom::NurbsSurface elliptic_tube(double a, double b, double length, const Vec3& base, const Vec3& axis) {
  const Vec3 z = axis.normalized();
  const Vec3 x = (std::abs(z.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX()).cross(z).normalized();
  const Vec3 y = z.cross(x);
  std::vector<Vec3> section;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * kPi * k / 12;
    section.push_back(base + a * std::cos(t) * x + b * std::sin(t) * y);
  }
  return geom::extrusion(geom::interpolate_cubic<3>(section, true), length * z, 3, 4);
}

// The tube's wall as a face, and the loop once around it at v = `at`: run towards -u to keep
// the part below the loop, towards +u to keep the part above.
struct Tube {
  TrimmedPatch wall;
  connect::BaseFace loop;
};

// `slant` > 0: the wall's lower end cut obliquely, a polygon rising to v = slant and back.
Tube tube(const geom::NurbsSurface& s, double at, bool keep_below, double slant = 0.0) {
  std::vector<Vec2> boundary;
  const int cuts = slant > 0.0 ? 24 : 1;
  for (int k = 0; k <= cuts; ++k) {
    const double f = static_cast<double>(k) / cuts;
    boundary.emplace_back(s.first_u() + f * (s.last_u() - s.first_u()), 0.5 * slant * (1 - std::cos(2 * kPi * f)));
  }
  boundary.emplace_back(s.last_u(), 1);
  boundary.emplace_back(s.first_u(), 1);
  Tube t{.wall = trim_surface(s, {{closed_polygon(boundary), TrimRole::kIsland}}, 1e-9),
         .loop = {.surface = s, .reversed = false, .polygon = {}, .period_u = s.last_u() - s.first_u()}};
  const int vertices = 48;
  for (int k = 0; k <= vertices; ++k) {
    const double f = static_cast<double>(k) / vertices;
    t.loop.polygon.emplace_back(keep_below ? s.last_u() - f * t.loop.period_u : s.first_u() + f * t.loop.period_u, at);
  }
  // The wall's end on the kept side stays where it is (where the tube would meet the rest of
  // its part).
  for (const std::vector<geom::NurbsCurve2>& end : connect::end_paths(t.wall, 0)) {
    if ((end.front().evaluate(end.front().first_param()).y() < at) == keep_below) {
      t.loop.held.insert(t.loop.held.end(), end.begin(), end.end());
    }
  }
  return t;
}

// The bent surface: a cubic profile across x at `height`, bent up at both sides and tilted,
// extruded 4 along y (a cubic in 4 spans across), with a round hole of `radius` (in its unit
// domain) at `hole`; faces down.
TrimmedPatch holed_sheet(double height, const Vec2& hole, double radius) {
  std::vector<Vec3> profile;
  for (int k = 0; k <= 8; ++k) {
    const double x = -2 + 0.5 * k;
    profile.emplace_back(x, -2.0, height + 0.06 * x * x + 0.1 * x);
  }
  const geom::NurbsSurface s = geom::extrusion(geom::interpolate_cubic<3>(profile, false), Vec3(0, 4, 0), 3, 4);
  const double u0 = s.first_u(), u1 = s.last_u(), m = 0.02 * (u1 - u0);
  const std::vector<Vec2> frame{{u0 + m, 0.02}, {u1 - m, 0.02}, {u1 - m, 0.98}, {u0 + m, 0.98}};
  TrimmedPatch p = trim_surface(s, {{closed_polygon(frame), TrimRole::kIsland}, {circle_curve(hole, radius), TrimRole::kLake}}, 1e-9);
  p.reversed = true;
  return p;
}

void write(const connect::Connection& c, const TrimmedPatch& a, int a_loop, const TrimmedPatch& b, int b_loop,
           const std::string& stem, const std::string& name) {
  const connect::ConnectionQuality& q = c.quality;
  fmt::print("{:<18} {:>6} {:>10.3g} {:>12.3g} {:>12.3g} {:>12.3g}\n", name, c.net.pieces(), q.g0_max,
             q.g1_constraint_degrees, q.g1_max_degrees, q.interior_c1);
  if (!c.warning.empty()) fmt::print("warning: {}\n", c.warning);
  Model m;
  m.tolerance = 1e-6;
  m.open_shells.push_back(connect::connection_shell(c, a, a_loop, b, b_loop, m.tolerance));
  save_text(stem + ".btx", m);
#if BREP_WITH_OCCT
  io::export_model(stem + ".step", m);
#endif
  examples::write_zebra_png(m, stem + "_zebra.png", Vec3(-0.55, 0.75, -0.35));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: connect_cylinders OUT_DIR\n"
                 "Connects an elliptic cylinder with a bent surface (w = 0.33) and two elliptic cylinders of\n"
                 "different orientations (w = 0.1 and 1.0) along loops around them; prints the quality, writes\n"
                 "the shells (.btx, .step with OCCT) and zebra PNGs to OUT_DIR.\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    fmt::print("{:<18} {:>6} {:>10} {:>12} {:>12} {:>12}\n", "case", "blends", "G0 max", "G1 at pts", "G1 max",
               "C1 inside");
    {
      const Tube cylinder = tube(elliptic_tube(0.6, 0.4, 1.5, Vec3::Zero(), Vec3::UnitZ()), 0.8, true);
      const TrimmedPatch sheet = holed_sheet(2.8, Vec2(0.5, 0.5), 0.19);
      connect::ConnectOptions o;
      o.tension = {0.33, 0.33};
      const connect::Connection c = connect::connect_faces(cylinder.loop, connect::base_face(sheet, 1, 8, "sheet"), o);
      write(c, cylinder.wall, 0, sheet, 1, dir + "/cylinder_to_sheet", "cylinder to sheet");
    }
    const Tube lower = tube(elliptic_tube(0.6, 0.4, 1.5, Vec3::Zero(), Vec3::UnitZ()), 0.85, true);
    const Tube upper = tube(elliptic_tube(0.45, 0.3, 1.5, Vec3(0.4, 0.0, 2.9), Vec3(0.5, 0.2, 1.0)), 0.15, false);
    for (const double w : {0.1, 1.0}) {
      connect::ConnectOptions o;
      o.tension = {w, w};
      const connect::Connection c = connect::connect_faces(lower.loop, upper.loop, o);
      write(c, lower.wall, 0, upper.wall, 0, fmt::format("{}/cylinders_w{}", dir, w), fmt::format("cylinders, w = {}", w));
    }
    // A tube's wall as a file, its upper end under examples/data/connect_upper.btx's hole, its
    // lower end cut obliquely: `brep connect` takes it (examples/data has it), connects the end
    // that faces the hole and keeps the wall down to the oblique end.
    {
      Model m;
      m.open_shells.push_back(
          single_face_shell(tube(elliptic_tube(0.5, 0.35, 1.2, Vec3(0.2, -0.1, 0.0), Vec3::UnitZ()), 0.5, true, 0.3).wall,
                            m.tolerance));
      save_text(dir + "/connect_tube.btx", m);
    }
    fmt::print("wrote {}/cylinder_to_sheet, cylinders_w0.1, cylinders_w1 (.btx{}, _zebra.png), connect_tube.btx\n", dir,
               BREP_WITH_OCCT ? ", .step" : "");
  } catch (const Error& e) {
    std::cerr << "connect_cylinders: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
