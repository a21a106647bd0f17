#pragma once
// A hierarchical spline surface (Forsey and Bartels 1988) held as the trimmed-NURBS seed's
// section 6 holds it: one NURBS surface r and regions D_i = A_(i-1) - A_i, A_0 = U x V and A_i
// a union of rectangles, each level a rectangular trimmed patch refined from the level above.
//
// Every patch but the root (the base surface, level 0) is its parent's surface restricted to a
// rectangle of the parent's domain (knot insertion to full multiplicity at the sides), refined
// by more knot insertion, plus its own edits. The edits are kept as offsets of homogeneous
// control points from the refined parent, so a detail rides on the coarser surface: editing a
// parent moves its children with it. Only points inside the frame of order - 1 rows and columns
// along every side may move; the frame fixes the patch's boundary and its derivatives across it
// up to order - 2, so every level meets the one around it with the original C^(degree - 1)
// continuity (for a clamped patch, the d-th derivative at a side depends on the d + 1 rows
// nearest it). All patches keep the base surface's parameters: a point (u, v) is the same
// point of the domain at every level.

#include <optional>
#include <vector>

#include "geom/nurbs_surface.hpp"
#include "hss/parameter_rect.hpp"

namespace brep::hss {

// How finely a new level is refined: every knot span of the parent inside the rectangle is cut
// into `splits` equal spans. 0: the fewest splits (at least 2) that leave at least two movable
// control points in that direction.
struct Refinement {
  int splits_u = 0;
  int splits_v = 0;
};

// Control points [i0, i1) x [j0, j1) of one patch's net: the ones an edit may move.
struct ControlRange {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  bool contains(int i, int j) const { return i >= i0 && i < i1 && j >= j0 && j < j1; }
  int count() const { return (i1 > i0 && j1 > j0) ? (i1 - i0) * (j1 - j0) : 0; }
};

class HierarchicalSurface {
 public:
  // Throws brep::Error when the base surface's degree is below 1 in a direction.
  explicit HierarchicalSurface(geom::NurbsSurface base);

  // Patch 0 is the base surface; refine() appends patches, so a parent's index is always below
  // its children's.
  int patch_count() const { return static_cast<int>(patches_.size()); }
  int parent(int patch) const { return node(patch).parent; }
  int level(int patch) const { return node(patch).level; }
  int depth() const;  // the deepest level
  const ParameterRect& rect(int patch) const { return node(patch).rect; }
  const std::vector<int>& children(int patch) const { return node(patch).children; }
  // The patch's current surface, on its rectangle (the base surface on the whole domain).
  const geom::NurbsSurface& surface(int patch) const { return node(patch).surface; }
  // The control points an edit may move (all of them for the base surface).
  ControlRange movable(int patch) const;

  // A new level: `rect` of `parent`'s rectangle (sides may touch it; no overlap with the
  // parent's other children), refined. Sides within 1e-10 x the domain's size of the parent's
  // or a sibling's sides, or of the parent's knots, are snapped onto them. Returns the new patch's index. Throws brep::Error naming
  // the patch and the rectangle when the rectangle is empty, leaves the parent or overlaps a
  // sibling, or when the refinement leaves no control point free to move.
  int refine(int parent, const ParameterRect& rect, const Refinement& refinement = {});

  // Edits of one control point of one patch. Each throws brep::Error naming the patch and the
  // point when it lies in the fixed frame (or outside the net), when a coordinate is not finite
  // or a weight not positive; the surface is left as it was.
  void set_control_point(int patch, int i, int j, const geom::Vec3& position, std::optional<double> weight = {});
  void move_control_point(int patch, int i, int j, const geom::Vec3& displacement);
  void set_weight(int patch, int i, int j, double weight);

  // The finest patch whose rectangle holds (u, v); throws brep::Error outside the domain.
  int patch_at(double u, double v) const;
  // The surface the hierarchy represents: the finest patch's surface at (u, v).
  geom::Vec3 evaluate(double u, double v) const;

 private:
  struct Node {
    int parent = -1;
    int level = 0;
    ParameterRect rect;
    std::vector<double> inserted_u, inserted_v;  // knots added inside the rectangle
    std::vector<geom::Vec4> offsets;              // homogeneous, one per control point
    std::vector<int> children;
    geom::NurbsSurface surface;
  };

  // Sides within kSnap x the domain's size of the parent's sides, a sibling's or a knot of the
  // parent are moved onto them, so that regions meet exactly instead of leaving slivers (0.1 +
  // 0.2 against 0.3) and no knot span is a rounding error wide.
  static constexpr double kSnap = 1e-10;
  ParameterRect snapped(int parent, ParameterRect r) const;
  const Node& node(int patch) const;
  Node& node(int patch);
  geom::NurbsSurface refined_parent(const Node& n) const;
  void rebuild(int patch);
  void rebuild_descendants(int patch);
  void check_movable(int patch, int i, int j) const;
  void set_homogeneous(int patch, int i, int j, const geom::Vec4& target);

  geom::NurbsSurface base_;
  std::vector<Node> patches_;
};

}  // namespace brep::hss
