#include "hss/trimmed_levels.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "geom/curve_on_surface.hpp"
#include "geom/line_segment.hpp"
#include "hss/rectilinear_boundaries.hpp"

namespace brep::hss {

namespace {

using geom::Vec2;

// Every rectangle side along one direction, sorted and without repeats. Sides that meet were
// snapped together when the levels were made, so equal means equal.
std::vector<double> grid_lines(const HierarchicalSurface& s, bool along_u) {
  std::vector<double> out;
  for (int p = 0; p < s.patch_count(); ++p) {
    const ParameterRect& r = s.rect(p);
    out.push_back(along_u ? r.u0 : r.v0);
    out.push_back(along_u ? r.u1 : r.v1);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The finest patch over each grid cell, cell (a, b) at a * ny + b.
std::vector<int> cell_owners(const HierarchicalSurface& s, const std::vector<double>& us, const std::vector<double>& vs) {
  const int nx = static_cast<int>(us.size()) - 1;
  const int ny = static_cast<int>(vs.size()) - 1;
  std::vector<int> owner(static_cast<std::size_t>(nx * ny));
  for (int a = 0; a < nx; ++a) {
    for (int b = 0; b < ny; ++b) {
      const std::size_t k = static_cast<std::size_t>(a) * static_cast<std::size_t>(ny) + static_cast<std::size_t>(b);
      owner[k] = s.patch_at(0.5 * (us[static_cast<std::size_t>(a)] + us[static_cast<std::size_t>(a) + 1]),
                            0.5 * (vs[static_cast<std::size_t>(b)] + vs[static_cast<std::size_t>(b) + 1]));
    }
  }
  return owner;
}

}  // namespace

TrimmedLevels trimmed_levels(const HierarchicalSurface& surface) {
  const std::vector<double> us = grid_lines(surface, true);
  const std::vector<double> vs = grid_lines(surface, false);
  const int nx = static_cast<int>(us.size()) - 1;
  const int ny = static_cast<int>(vs.size()) - 1;
  const auto loops = boundary_loops(nx, ny, cell_owners(surface, us, vs), surface.patch_count());
  const ParameterRect& whole = surface.rect(0);
  const double tol = 1e-9 * std::max(whole.width(), whole.height());

  std::vector<TrimmedPatch> patches;
  std::vector<Edge> edges;
  TrimmedLevels out{.shell = {}, .patch_of_face = {}};
  // A run between patches p < q is one edge, met once from each side.
  std::map<std::tuple<int, int, int, int, int, int>, EdgeId> shared;
  auto corner = [&](int x, int y) { return Vec2(us[static_cast<std::size_t>(x)], vs[static_cast<std::size_t>(y)]); };
  for (int p = 0; p < surface.patch_count(); ++p) {
    if (loops[static_cast<std::size_t>(p)].empty()) continue;
    const geom::NurbsSurface& s = surface.surface(p);
    std::vector<TrimLoop> trims;
    for (const BoundaryLoop& loop : loops[static_cast<std::size_t>(p)]) {
      std::vector<TrimSegment> segments;
      for (const BoundaryRun& r : loop) {
        TrimSegment seg{.curve = geom::line_segment<2>(corner(r.x0, r.y0), corner(r.x1, r.y1)), .edge = {}};
        const auto key = std::make_tuple(std::min(p, r.beyond), std::max(p, r.beyond), std::min(r.x0, r.x1),
                                         std::min(r.y0, r.y1), std::max(r.x0, r.x1), std::max(r.y0, r.y1));
        const auto found = r.beyond >= 0 ? shared.find(key) : shared.end();
        if (found != shared.end()) {
          seg.edge = found->second;
        } else {
          seg.edge = EdgeId{static_cast<int>(edges.size())};
          edges.push_back(Edge{.curve = geom::exact_image(s, seg.curve), .degenerate = false, .uses = {}});
          if (r.beyond >= 0) shared.emplace(key, seg.edge);
        }
        segments.push_back(std::move(seg));
      }
      trims.emplace_back(std::move(segments));
    }
    patches.push_back(TrimmedPatch{.surface = s, .region = CsgTree2D::from_handedness(std::move(trims), tol), .reversed = false});
    out.patch_of_face.push_back(p);
  }
  out.shell = Solid(std::move(patches), std::move(edges));
  return out;
}

Model to_model(const HierarchicalSurface& surface) {
  Model m;
  m.open_shells.push_back(trimmed_levels(surface).shell);
  return m;
}

}  // namespace brep::hss
