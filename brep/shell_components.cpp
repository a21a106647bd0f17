#include "brep/shell_components.hpp"

#include <numeric>

namespace brep {

std::vector<std::vector<int>> shell_components(const Solid& s) {
  const std::size_t n = s.patches().size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const Edge& e : s.edges()) {
    for (std::size_t k = 1; k < e.uses.size(); ++k) {
      const std::size_t a = root(static_cast<std::size_t>(e.uses[0].patch));
      const std::size_t b = root(static_cast<std::size_t>(e.uses[k].patch));
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::vector<int>> out;
  std::vector<int> slot(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = root(i);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot[r])].push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace brep
