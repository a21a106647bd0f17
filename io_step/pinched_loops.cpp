#include "io_step/pinched_loops.hpp"

namespace brep::io {

std::vector<std::vector<int>> split_pinched_loop(std::span<const SegmentStart> starts, double parametric_tolerance) {
  std::vector<std::vector<int>> out;
  std::vector<int> path;  // segments not yet in a closed loop, in order
  for (int k = 0; k < static_cast<int>(starts.size()); ++k) {
    const SegmentStart& here = starts[static_cast<std::size_t>(k)];
    // The path since it last passed here is a closed loop of its own.
    for (std::size_t j = 0; j < path.size(); ++j) {
      const SegmentStart& before = starts[static_cast<std::size_t>(path[j])];
      if (before.vertex != here.vertex || (before.uv - here.uv).norm() > parametric_tolerance) continue;
      out.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(j), path.end());
      path.resize(j);
      break;
    }
    path.push_back(k);
  }
  if (!path.empty()) out.push_back(std::move(path));
  return out;
}

}  // namespace brep::io
