// User-defined trimming from arbitrary drawings: polygons, splines and circles, islands and
// lakes, crossing, nested, degenerate or outside the domain: a trimmed patch whose region
// classifies points, or a brep::Error, never a crash or a hang.
#include <vector>

#include "base/error.hpp"
#include "brep/user_trimming.hpp"
#include "fuzz/fuzz_input.hpp"

using brep::fuzz::FuzzInput;
using brep::geom::Vec2;
using brep::geom::Vec3;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const brep::geom::NurbsSurface plane(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                                       {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
  try {
    std::vector<brep::UserTrimCurve> curves;
    const int count = in.small(1, 5);
    for (int k = 0; k < count; ++k) {
      const brep::TrimRole role = in.byte() % 2 ? brep::TrimRole::kIsland : brep::TrimRole::kLake;
      const int kind = in.small(0, 2);
      if (kind == 2) {
        curves.push_back({brep::circle_curve(Vec2(in.in(-0.2, 1.2), in.in(-0.2, 1.2)), in.in(-0.1, 0.8)), role});
        continue;
      }
      std::vector<Vec2> p;
      const int n = in.small(2, 12);
      for (int i = 0; i < n; ++i) p.emplace_back(in.in(-0.2, 1.2), in.in(-0.2, 1.2));
      curves.push_back({kind == 0 ? brep::closed_polygon(p) : brep::closed_spline(p), role});
    }
    const brep::TrimmedPatch t = brep::trim_surface(plane, curves, 1e-9);
    (void)t.region.area();
    for (int k = 0; k < 8; ++k) (void)t.region.classify(Vec2(in.in(0, 1), in.in(0, 1)), 1e-9);
  } catch (const brep::Error&) {
  }
  return 0;
}
