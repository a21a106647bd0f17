#include "pmc/shell_placement.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "brep/mass_properties.hpp"
#include "brep/shell_components.hpp"
#include "pmc/classify.hpp"

namespace brep::pmc {

namespace {

using geom::Vec2;
using geom::Vec3;

// Points of the patch inside its trimmed region, off its trims: a kGrid x kGrid grid over the
// region's box, the points of it that the region holds.
std::vector<Vec3> points_inside(const TrimmedPatch& p, double linear) {
  constexpr int kGrid = 3;
  const double ptol = parametric_tolerance(p.surface, linear);
  geom::Box2 box;
  for (const CsgNode& node : p.region.nodes()) box.extend(node.loop.bounds());
  std::vector<Vec3> out;
  if (box.is_empty()) return out;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const Vec2 q = box.min + (box.max - box.min).cwiseProduct(Vec2((i + 0.5) / kGrid, (j + 0.5) / kGrid));
      if (p.region.classify(q, ptol) == Containment::kIn) out.push_back(p.surface.evaluate(q.x(), q.y()));
    }
  }
  return out;
}

}  // namespace

std::vector<Vec3> shell_probes(const Solid& shell, double linear, int count) {
  // Each patch's points are found when first needed: a shell of many patches gives its count
  // from the first few.
  std::vector<std::optional<std::vector<Vec3>>> of_patch(shell.patches().size());
  std::vector<Vec3> out;
  for (std::size_t k = 0; static_cast<int>(out.size()) < count; ++k) {
    bool any = false;
    for (std::size_t i = 0; i < of_patch.size() && static_cast<int>(out.size()) < count; ++i) {
      if (!of_patch[i]) of_patch[i] = points_inside(shell.patches()[i], linear);
      if (k >= of_patch[i]->size()) continue;
      out.push_back((*of_patch[i])[k]);
      any = true;
    }
    if (!any) break;
  }
  return out;
}

namespace {

struct Shell {
  std::vector<int> patches;
  Solid solid;  // its patches alone, for the classifier
  double volume = 0.0;
  std::vector<Vec3> probes;
};

// How a void's probes fall against another shell's enclosure (points on it are left out).
struct Placement {
  int in = 0, out = 0;
  Vec3 first_out = Vec3::Zero();
};
Placement placement(const SolidClassifier& shell, const std::vector<Vec3>& probes) {
  Placement p;
  for (const Vec3& x : probes) {
    const Containment c = shell.classify(x);
    if (c == Containment::kIn) ++p.in;
    if (c == Containment::kOut && p.out++ == 0) p.first_out = x;
  }
  return p;
}

std::string point_text(const Vec3& p) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x(), p.y(), p.z()); }

}  // namespace

std::vector<Defect> void_placement_defects(const Solid& solid, const ShellPlacementOptions& options) {
  const std::vector<std::vector<int>> parts = shell_components(solid);
  if (parts.size() < 2) return {};
  std::vector<Shell> shells(parts.size());
  int outer = -1, outers = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::vector<TrimmedPatch> patches;
    for (const int i : parts[k]) patches.push_back(solid.patch(i));
    shells[k].patches = parts[k];
    shells[k].volume = mass_properties(patches).volume;
    shells[k].solid = Solid(std::move(patches), solid.edges());
    if (shells[k].volume > 0.0) {
      outer = static_cast<int>(k);
      ++outers;
    }
  }
  if (outers != 1) return {};  // brep::check's to report
  for (std::size_t k = 0; k < shells.size(); ++k) {
    if (static_cast<int>(k) == outer) continue;
    shells[k].probes = shell_probes(shells[k].solid, options.tolerance.linear, options.probes_per_void);
  }
  const ClassifyOptions classify_options{.tolerance = options.tolerance.linear};
  std::vector<std::unique_ptr<SolidClassifier>> classifiers;
  for (const Shell& s : shells) classifiers.push_back(std::make_unique<SolidClassifier>(s.solid, classify_options));
  std::vector<Defect> out;
  const Shell& outside = shells[static_cast<std::size_t>(outer)];
  for (std::size_t v = 0; v < shells.size(); ++v) {
    if (static_cast<int>(v) == outer || shells[v].probes.empty()) continue;
    const Shell& hole = shells[v];
    const Placement p = placement(*classifiers[static_cast<std::size_t>(outer)], hole.probes);
    if (p.out > 0) {
      out.push_back({DefectKind::kMisnestedShells, hole.patches.front(), -1, -1,
                     fmt::format("the void of patch {} {} the outer shell (of patch {}): its point {} is outside it",
                                 hole.patches.front(), p.in > 0 ? "crosses" : "lies outside", outside.patches.front(),
                                 point_text(p.first_out))});
    }
    for (std::size_t w = 0; w < shells.size(); ++w) {
      if (w == v || static_cast<int>(w) == outer) continue;
      if (placement(*classifiers[w], hole.probes).in == 0) continue;
      out.push_back({DefectKind::kMisnestedShells, hole.patches.front(), -1, -1,
                     fmt::format("the void of patch {} lies inside the void of patch {}: a void holds no shell but a "
                                 "solid of its own",
                                 hole.patches.front(), shells[w].patches.front())});
    }
  }
  return out;
}

std::vector<Defect> solid_defects(const Solid& solid, const Tolerance& tol) {
  std::vector<Defect> defects = check(solid, tol);
  if (defects.empty()) defects = void_placement_defects(solid, {.tolerance = tol});
  return defects;
}

}  // namespace brep::pmc
