#include "brep/solid.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/radial_pairing.hpp"
#include "brep/trim_projection.hpp"
#include "geom/curve_on_surface.hpp"

namespace brep {

using geom::Vec3;

// Faces along one edge closer than this (radians) around it are tangent there: their order
// around the edge is not taken from their directions.
constexpr double kDistinctFaceAngle = 1e-6;

Solid::Solid(std::vector<TrimmedPatch> patches, std::vector<Edge> edges)
    : patches_(std::move(patches)), edges_(std::move(edges)) {
  derive_uses();
}

void Solid::derive_uses() {
  for (Edge& e : edges_) e.uses.clear();
  for (int p = 0; p < static_cast<int>(patches_.size()); ++p) {
    const CsgTree2D& region = patches_[static_cast<std::size_t>(p)].region;
    for (int l = 0; l < region.size(); ++l) {
      const auto& segments = region.loop(l).segments();
      for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
        const EdgeId id = segments[static_cast<std::size_t>(s)].edge;
        if (!id.valid()) continue;
        if (id.index >= static_cast<int>(edges_.size())) {
          throw Error(ErrorCode::kInvalidArgument,
                      fmt::format("patch {} loop {} segment {} names edge {} of {}", p, l, s, id.index, edges_.size()));
        }
        edges_[static_cast<std::size_t>(id.index)].uses.push_back({p, l, s});
      }
    }
  }
}

const TrimSegment& Solid::segment(const SegmentUse& use) const {
  return patch(use.patch).region.loop(use.loop).segments()[static_cast<std::size_t>(use.segment)];
}

int Solid::loop_count() const {
  int n = 0;
  for (const TrimmedPatch& p : patches_) n += p.region.size();
  return n;
}

namespace {

struct Image {
  SegmentUse use;
  Vec3 start, middle, end;
};

// The segment's 3D image, start and end swapped on a reversed patch: as the solid's outward
// orientation traverses it, so that twins always run in opposite directions.
Image image_of(const TrimmedPatch& patch, const SegmentUse& use, const TrimSegment& seg) {
  const auto& c = seg.curve;
  const geom::Vec2 a = c.evaluate(c.first_param());
  const geom::Vec2 m = c.evaluate(0.5 * (c.first_param() + c.last_param()));
  const geom::Vec2 b = c.evaluate(c.last_param());
  Image image{use, patch.surface.evaluate(a.x(), a.y()), patch.surface.evaluate(m.x(), m.y()),
              patch.surface.evaluate(b.x(), b.y())};
  if (patch.reversed) std::swap(image.start, image.end);
  return image;
}

}  // namespace

Solid link_by_geometry(std::vector<TrimmedPatch> patches, double tol) {
  std::vector<Image> images;
  for (int p = 0; p < static_cast<int>(patches.size()); ++p) {
    const CsgTree2D& region = patches[static_cast<std::size_t>(p)].region;
    for (int l = 0; l < region.size(); ++l) {
      const auto& segments = region.loop(l).segments();
      for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
        images.push_back(image_of(patches[static_cast<std::size_t>(p)], {p, l, s}, segments[static_cast<std::size_t>(s)]));
      }
    }
  }
  std::vector<Edge> edges;
  std::vector<bool> done(images.size(), false);
  auto assign = [&](const SegmentUse& u, EdgeId id) {
    patches[static_cast<std::size_t>(u.patch)].region.nodes()[static_cast<std::size_t>(u.loop)].loop.segments()
        [static_cast<std::size_t>(u.segment)].edge = id;
  };
  auto exact = [&](const SegmentUse& u) {
    const TrimmedPatch& patch = patches[static_cast<std::size_t>(u.patch)];
    return geom::exact_image(patch.surface, patch.region.loop(u.loop).segments()[static_cast<std::size_t>(u.segment)].curve);
  };
  // The middles agree, or (two parametrisations of one curve, a u-line and a fitted pcurve,
  // put their parameter middles apart) each middle lies on the other's image.
  auto same_middle = [&](const Image& a, const Image& b) {
    if ((a.middle - b.middle).norm() <= tol) return true;
    const auto on = [&](const SegmentUse& u, const geom::Vec3& x) {
      const TrimmedPatch& patch = patches[static_cast<std::size_t>(u.patch)];
      return nearest_on_trim(patch.surface, patch.region.loop(u.loop).segments()[static_cast<std::size_t>(u.segment)].curve, x)
                 .distance <= tol;
    };
    return on(a.use, b.middle) && on(b.use, a.middle);
  };
  // More than two segments along one edge: twins by their order around it. False (nothing
  // linked) when that order is ambiguous.
  auto link_around_edge = [&](std::size_t i, const std::vector<std::size_t>& opposite,
                              const std::vector<std::size_t>& alongside) {
    std::vector<std::size_t> group{i};
    group.insert(group.end(), opposite.begin(), opposite.end());
    group.insert(group.end(), alongside.begin(), alongside.end());
    std::vector<SegmentUse> uses;
    for (const std::size_t g : group) uses.push_back(images[g].use);
    const Image& a = images[i];
    const auto pairs = pair_around_edge(patches, uses, a.end - a.start, kDistinctFaceAngle);
    if (!pairs) return false;
    for (const auto& [x, y] : *pairs) {
      const Image& p = images[group[static_cast<std::size_t>(x)]];
      const Image& q = images[group[static_cast<std::size_t>(y)]];
      if ((p.start - q.end).norm() > tol || (p.end - q.start).norm() > tol) return false;  // not twins
    }
    for (const auto& [x, y] : *pairs) {
      const EdgeId id{static_cast<int>(edges.size())};
      Edge edge;
      edge.curve = exact(uses[static_cast<std::size_t>(x)]);
      assign(uses[static_cast<std::size_t>(x)], id);
      assign(uses[static_cast<std::size_t>(y)], id);
      edges.push_back(std::move(edge));
    }
    for (const std::size_t g : group) done[g] = true;
    return true;
  };
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (done[i]) continue;
    const Image& a = images[i];
    done[i] = true;
    const EdgeId id{static_cast<int>(edges.size())};
    Edge edge;
    if ((a.start - a.middle).norm() <= tol && (a.end - a.middle).norm() <= tol) {
      edge.degenerate = true;
    } else {
      std::vector<std::size_t> opposite, alongside;
      for (std::size_t j = i + 1; j < images.size(); ++j) {
        const Image& b = images[j];
        if (done[j]) continue;
        if ((a.start - b.end).norm() <= tol && (a.end - b.start).norm() <= tol && same_middle(a, b)) {
          opposite.push_back(j);
        } else if ((a.start - b.start).norm() <= tol && (a.end - b.end).norm() <= tol && same_middle(a, b)) {
          alongside.push_back(j);
        }
      }
      if (opposite.size() > 1 && link_around_edge(i, opposite, alongside)) continue;
      edge.curve = exact(a.use);
      if (!opposite.empty()) {
        done[opposite.front()] = true;
        assign(images[opposite.front()].use, id);
      }
    }
    assign(a.use, id);
    edges.push_back(std::move(edge));
  }
  return Solid(std::move(patches), std::move(edges));
}

}  // namespace brep
