#include "boolean/result_solids.hpp"

#include <algorithm>

#include "boolean/unmatched_edges.hpp"
#include "brep/mass_properties.hpp"
#include "brep/shell_components.hpp"
#include "pmc/classify.hpp"
#include "pmc/shell_placement.hpp"

namespace brep::boolean {

namespace {

// Whether the outer shell holds the void: its probes, points inside its patches, are in, none
// out (a void touching its outer shell at a vertex or along an edge has probes off them).
constexpr int kVoidProbes = 3;
bool holds(const pmc::SolidClassifier& outer, const std::vector<geom::Vec3>& probes) {
  int in = 0;
  for (const geom::Vec3& p : probes) {
    const Containment c = outer.classify(p);
    if (c == Containment::kOut) return false;
    in += c == Containment::kIn;
  }
  return in > 0;
}

}  // namespace

std::vector<Solid> assemble_solids(std::vector<TrimmedPatch> patches, double link_tol, double tol) {
  std::vector<Solid> out;
  if (patches.empty()) return out;
  Solid all = link_by_geometry(patches, link_tol);
  if (split_unmatched_segments(all, patches, link_tol)) all = link_by_geometry(patches, link_tol);
  const std::vector<std::vector<int>> parts = shell_components(all);
  if (parts.size() == 1) {
    out.push_back(std::move(all));
    return out;
  }
  struct Shell {
    std::vector<int> patches;
    Solid solid;
    double volume;
  };
  std::vector<Shell> outers, voids;
  for (const std::vector<int>& part : parts) {
    std::vector<TrimmedPatch> mine;
    for (const int i : part) mine.push_back(patches[static_cast<std::size_t>(i)]);
    Solid shell = link_by_geometry(std::move(mine), link_tol);
    const double v = mass_properties(shell).volume;
    (v >= 0.0 ? outers : voids).push_back({part, std::move(shell), v});
  }
  // Each void goes to the smallest outer shell that holds it (shells nest: a ball in the void
  // of a hollow ball is an outer shell of its own).
  std::vector<std::vector<int>> held(outers.size());
  for (std::size_t v = 0; v < voids.size(); ++v) {
    const std::vector<geom::Vec3> probes = pmc::shell_probes(voids[v].solid, tol, kVoidProbes);
    int best = -1;
    for (std::size_t o = 0; o < outers.size(); ++o) {
      if (best >= 0 && outers[o].volume >= outers[static_cast<std::size_t>(best)].volume) continue;
      if (holds(pmc::SolidClassifier(outers[o].solid, {tol}), probes)) best = static_cast<int>(o);
    }
    if (best < 0) {  // held by none (it cannot be): keep it with the largest
      best = static_cast<int>(std::max_element(outers.begin(), outers.end(), [](const Shell& a, const Shell& b) {
                                return a.volume < b.volume;
                              }) - outers.begin());
    }
    if (!outers.empty()) held[static_cast<std::size_t>(best)].push_back(static_cast<int>(v));
  }
  if (outers.empty()) {  // only inward shells: not a solid; keep them as they were linked
    out.push_back(std::move(all));
    return out;
  }
  for (std::size_t o = 0; o < outers.size(); ++o) {
    if (held[o].empty()) {
      out.push_back(std::move(outers[o].solid));
      continue;
    }
    std::vector<TrimmedPatch> mine;
    for (const int i : outers[o].patches) mine.push_back(patches[static_cast<std::size_t>(i)]);
    for (const int v : held[o]) {
      for (const int i : voids[static_cast<std::size_t>(v)].patches) mine.push_back(patches[static_cast<std::size_t>(i)]);
    }
    out.push_back(link_by_geometry(std::move(mine), link_tol));
  }
  return out;
}

Solid merge_shells(const std::vector<Solid>& solids, double link_tol) {
  if (solids.size() == 1) return solids.front();
  std::vector<TrimmedPatch> patches;
  for (const Solid& s : solids) patches.insert(patches.end(), s.patches().begin(), s.patches().end());
  return link_by_geometry(std::move(patches), link_tol);
}

}  // namespace brep::boolean
