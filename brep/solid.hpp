#pragma once
// Solids: trimmed patches plus the edge table that links the trim segments two patches share.
// A Model holds several solids (files often hold assemblies) and, kept apart, open shells.

#include <optional>
#include <string>
#include <vector>

#include "base/tolerance.hpp"
#include "brep/trimmed_patch.hpp"
#include "geom/nurbs_curve.hpp"

namespace brep {

// Where a segment sits: patch index, loop (node) index in its CSG tree, segment index.
struct SegmentUse {
  int patch = -1;
  int loop = -1;
  int segment = -1;
  auto operator<=>(const SegmentUse&) const = default;
};

struct Edge {
  // The 3D curve, oriented as the first use traverses it; absent for degenerate edges.
  std::optional<geom::NurbsCurve3> curve;
  // A degenerate edge's 3D image is one point (a sphere's pole): its segment has no twin.
  bool degenerate = false;
  // Filled from the segments' EdgeIds: two uses for a manifold edge (possibly in the same
  // patch: the seam of a closed surface), one for a degenerate edge.
  std::vector<SegmentUse> uses;
};

class Solid {
 public:
  Solid() = default;
  // The uses of every edge are derived from the segments' EdgeIds.
  Solid(std::vector<TrimmedPatch> patches, std::vector<Edge> edges);

  const std::vector<TrimmedPatch>& patches() const { return patches_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const TrimmedPatch& patch(int i) const { return patches_[static_cast<std::size_t>(i)]; }
  const Edge& edge(EdgeId id) const { return edges_[static_cast<std::size_t>(id.index)]; }
  const TrimSegment& segment(const SegmentUse& use) const;
  int loop_count() const;

 private:
  void derive_uses();
  std::vector<TrimmedPatch> patches_;
  std::vector<Edge> edges_;
};

// Links the segments of the patches into edges by their 3D images: two segments whose images
// run between the same points in opposite directions (start and end within `tol`, and the
// middles too, or each middle on the other's image when their parametrisations differ)
// become one edge (where more than two run along one edge, twins by their order around it:
// brep/radial_pairing.hpp); a segment whose image is a point becomes a degenerate edge. Edge curves are
// the exact images where geom::exact_image has them. Segments left alone get their own edge.
Solid link_by_geometry(std::vector<TrimmedPatch> patches, double tol);

struct Model {
  std::vector<Solid> solids;
  std::vector<Solid> open_shells;  // faces that bound no volume, kept as the file had them
  // The linear tolerance the model's geometry meets (files often carry looser ones than the
  // engine's default).
  double tolerance = Tolerance{}.linear;
  // The unit of every coordinate, as the file it came from had it ("mm", "m", "inch", ...);
  // writers record it, readers keep it, nothing scales.
  std::string length_unit = "mm";
};

}  // namespace brep
