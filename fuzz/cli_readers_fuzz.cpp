// The CLI's text inputs: `brep classify`'s points files and `brep trim`'s loops files (the
// first byte picks which), with the curves read then trimming a unit square: the points or
// the trimmed face, or a brep::Error naming the line, never a crash or a hang.
#include <sstream>
#include <string>

#include "apps/loops_reader.hpp"
#include "apps/points_reader.hpp"
#include "base/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::istringstream text(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    if (data[0] % 2 == 0) {
      (void)brep::cli::read_points(text, "points");
    } else {
      using brep::geom::Vec3;
      const brep::geom::NurbsSurface square(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2,
                                            {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
      std::vector<brep::UserTrimCurve> curves;
      for (const brep::cli::DrawnCurve& c : brep::cli::read_loops(text, "loops")) curves.push_back(c.curve);
      (void)brep::trim_surface(square, curves, 1e-9);
    }
  } catch (const brep::Error&) {
  }
  return 0;
}
