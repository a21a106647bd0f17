// A tour of geom/, the NURBS kernel: interpolate a vase profile, turn it into an exact surface
// of revolution, and query it (evaluation, normals, Bezier pieces and bounds, closest points,
// fitting, representation changes that keep the shape). Run:
//   geom_tour examples/data/vase_profile.txt out/
// It prints a report and writes out/vase_profile.csv (the profile sampled, for plotting).

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/arc_length.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "geom/degree_elevation.hpp"
#include "geom/fitting.hpp"
#include "geom/interpolation.hpp"
#include "geom/knot_insertion.hpp"
#include "geom/revolution.hpp"
#include "geom/splitting.hpp"

using namespace brep;
using geom::Vec3;

namespace {

std::vector<Vec3> read_profile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::kIo, fmt::format("{}: cannot open", path));
  std::vector<Vec3> points;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double r = 0.0, z = 0.0;
    std::string extra;
    if (!(fields >> r >> z) || (fields >> extra) || r < 0.0) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("{}:{}: expected 'radius height' with radius >= 0, got '{}'", path, number, line));
    }
    points.emplace_back(r, 0.0, z);
  }
  if (points.size() < 4) throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: need at least 4 points", path));
  return points;
}

double max_difference(const geom::NurbsSurface& a, const geom::NurbsSurface& b) {
  double worst = 0.0;
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double u = a.first_u() + (a.last_u() - a.first_u()) * i / 60.0;
      const double v = a.first_v() + (a.last_v() - a.first_v()) * j / 60.0;
      worst = std::max(worst, (a.evaluate(u, v) - b.evaluate(u, v)).norm());
    }
  }
  return worst;
}

void tour(const std::string& profile_path, const std::string& out_dir) {
  const std::vector<Vec3> points = read_profile(profile_path);
  fmt::print("profile: {} points from {}\n", points.size(), profile_path);

  // 1. Interpolation at centripetal parameters.
  const geom::NurbsCurve3 profile = geom::interpolate_cubic<3>(points, false);
  const std::vector<double> t = geom::centripetal_parameters<3>(points, false);
  double through = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) through = std::max(through, (profile.evaluate(t[i]) - points[i]).norm());
  fmt::print("interpolated cubic: {} control points, passes through the points within {:.1e}\n", profile.size(),
             through);
  fmt::print("profile length: {:.12f}\n", geom::arc_length(profile));

  // 2. The exact surface of revolution.
  const geom::NurbsSurface vase = geom::revolve(profile, Vec3::Zero(), Vec3::UnitZ(), 2 * std::numbers::pi);
  const auto patches = geom::bezier_patches(vase);
  const geom::Box3 loose = geom::control_box(vase);
  const geom::Box3 tight = geom::tight_box(vase);
  fmt::print("vase surface: degrees ({}, {}), {} x {} control points, {} rational Bezier patches\n", vase.degree_u(),
             vase.degree_v(), vase.count_u(), vase.count_v(), patches.size());
  fmt::print("  control-net box volume {:.4f}, Bezier-piece box volume {:.4f}\n", loose.extent().prod(),
             tight.extent().prod());
  double off_circle = 0.0;
  for (int j = 0; j <= 50; ++j) {
    const double v = vase.first_v() + (vase.last_v() - vase.first_v()) * j / 50.0;
    const Vec3 p = profile.evaluate(v);
    for (int i = 0; i <= 50; ++i) {
      const Vec3 q = vase.evaluate(vase.first_u() + (vase.last_u() - vase.first_u()) * i / 50.0, v);
      off_circle = std::max(off_circle, std::abs(std::hypot(q.x(), q.y()) - p.x()) + std::abs(q.z() - p.z()));
    }
  }
  fmt::print("  every parallel is a circle of the profile's radius within {:.1e}\n", off_circle);
  const double u = 1.0, v = 0.5 * (vase.first_v() + vase.last_v());
  const geom::SurfaceD2 d = vase.evaluate_d2(u, v);
  const Vec3 n = vase.normal(u, v);
  fmt::print("  S({}, {:.3f}) = ({:.6f}, {:.6f}, {:.6f}), normal ({:.6f}, {:.6f}, {:.6f}), |Suv| = {:.6f}\n", u, v,
             d.point.x(), d.point.y(), d.point.z(), n.x(), n.y(), n.z(), d.duv.norm());

  // 3. Closest points, every local minimum considered.
  for (const Vec3& q : {Vec3(0.2, 0.0, 2.0), Vec3(3.0, 1.0, 1.5), Vec3(0.3, -0.2, 5.5)}) {
    const auto minima = geom::local_minima(vase, q);
    const auto& best = minima.front();
    fmt::print("closest point to ({}, {}, {}): distance {:.9f} at (u, v) = ({:.6f}, {:.6f}); {} local minima seen\n",
               q.x(), q.y(), q.z(), best.distance, best.u, best.v, minima.size());
  }

  // 4. Least-squares fitting of a dense sampling, with the deviation achieved.
  std::vector<Vec3> samples;
  for (int i = 0; i <= 200; ++i) samples.push_back(profile.evaluate(i / 200.0));
  for (int count : {6, 10, 16}) {
    const geom::CurveFit<3> fit = geom::fit_least_squares<3>(samples, 3, count);
    fmt::print("fit with {:2} control points: max deviation {:.3e}\n", count, fit.max_deviation);
  }

  // 5. Representation changes that keep the shape.
  const std::vector<double> extra{0.25, 0.5, 0.75};
  fmt::print("knot refinement changes the surface by {:.1e}\n",
             max_difference(vase, geom::refine_knots(vase, geom::Direction::kV, extra)));
  fmt::print("degree elevation changes the surface by {:.1e}\n",
             max_difference(vase, geom::elevate_degree(vase, geom::Direction::kU, 1)));

  const std::string csv = out_dir + "/vase_profile.csv";
  std::ofstream out(csv);
  if (!out) throw Error(ErrorCode::kIo, fmt::format("{}: cannot write", csv));
  out << "t,radius,height\n";
  for (int i = 0; i <= 400; ++i) {
    const Vec3 p = profile.evaluate(i / 400.0);
    out << fmt::format("{:.6f},{:.9f},{:.9f}\n", i / 400.0, p.x(), p.z());
  }
  fmt::print("wrote {}\n", csv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: geom_tour PROFILE.txt OUT_DIR\n";
    return 2;
  }
  try {
    tour(argv[1], argv[2]);
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
