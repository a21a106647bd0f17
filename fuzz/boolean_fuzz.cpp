// The Boolean on perturbed primitives: two of box, sphere, cylinder, cone, torus and blob,
// their sizes, places and axes drawn from the bytes (often near coincidence: offsets are
// snapped to multiples of a tolerance-sized step), combined by all three operations under a
// time limit: a result or a brep::Error, never a crash, a sanitizer report or a hang. Wrong
// volumes are the stress suite's business (brep stress); here only the outcome's kind is.
#include <cmath>

#include "base/error.hpp"
#include "boolean/boolean.hpp"
#include "brep/primitives.hpp"
#include "fuzz/fuzz_input.hpp"

using brep::fuzz::FuzzInput;
using brep::geom::Vec3;

namespace {

Vec3 direction(FuzzInput& in) {
  // Axis-aligned often (coincident faces), else anything.
  if (in.byte() % 2 == 0) {
    Vec3 v = Vec3::Zero();
    v[in.small(0, 2)] = in.byte() % 2 ? 1.0 : -1.0;
    return v;
  }
  return Vec3(in.in(-1, 1), in.in(-1, 1), in.in(-1, 1));
}

// A coordinate from a coarse grid plus a fine offset of a few tolerances.
double coordinate(FuzzInput& in) { return 0.25 * in.small(-6, 6) + 1e-7 * in.small(-20, 20); }

brep::Solid primitive(FuzzInput& in) {
  brep::Placement at{Vec3(coordinate(in), coordinate(in), coordinate(in)), direction(in), direction(in)};
  const auto size = [&] { return 0.25 * in.small(1, 8) + 1e-7 * in.small(-20, 20); };
  switch (in.small(0, 5)) {
    case 0: return brep::make_box(Vec3(size(), size(), size()), at);
    case 1: return brep::make_sphere(size(), at);
    case 2: return brep::make_cylinder(size(), size(), at);
    case 3: return brep::make_cone(size(), in.byte() % 2 ? 0.0 : size(), size(), at);
    case 4: {
      const double major = size();
      return brep::make_torus(major, major * in.in(0.05, 0.95), at);
    }
    default: return brep::make_blob(size(), in.in(0, 0.3), in.byte(), at);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  try {
    const brep::Solid a = primitive(in), b = primitive(in);
    brep::boolean::BooleanOptions options;
    options.threads = 1;
    options.time_limit = 5.0;  // under the sanitizers; libFuzzer's own limit is 20 s per input
    for (const auto op : {brep::boolean::Operation::kUnion, brep::boolean::Operation::kIntersection,
                          brep::boolean::Operation::kDifference}) {
      try {
        (void)brep::boolean::combine(op, a, b, options);
      } catch (const brep::Error&) {
      }
    }
  } catch (const brep::Error&) {  // parameters a primitive refuses (parallel axes)
  }
  return 0;
}
