#include "brep/region_faces.hpp"

namespace brep {

std::vector<CsgTree2D> region_faces(const CsgTree2D& region, double tol) {
  std::vector<CsgTree2D> out;
  int islands = 0;
  for (const CsgNode& n : region.nodes()) islands += n.island() ? 1 : 0;
  if (islands <= 1) {
    out.push_back(region);
    return out;
  }
  for (const CsgNode& n : region.nodes()) {
    if (!n.island()) continue;
    std::vector<TrimLoop> loops{n.loop};
    for (const int c : n.children) loops.push_back(region.nodes()[static_cast<std::size_t>(c)].loop);
    out.push_back(CsgTree2D::from_handedness(std::move(loops), tol));
  }
  return out;
}

}  // namespace brep
