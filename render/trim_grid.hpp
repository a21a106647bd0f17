#pragma once
// 2D point membership against a patch's trimmed region, fast enough for every pixel: a grid
// over the region's domain whose cells are In or Out as a whole (one exact classification per
// connected run of cells no trim passes near), and whose cells near a trim fall back to the
// exact CsgTree2D::classify.

#include <vector>

#include "brep/csg_tree.hpp"

namespace brep::render {

class TrimGrid {
 public:
  TrimGrid() = default;
  // `tol`: the parametric tolerance of the exact test near trims.
  TrimGrid(const CsgTree2D& region, const geom::Box2& domain, double tol, int cells = 256);

  // In or On the trimmed region (the exact test's answer near trims).
  bool contains(const geom::Vec2& uv) const;
  // Whether the parameter rectangle lies wholly in cells Out of the region (nothing of it is
  // kept: a ray need not look there).
  bool outside(const geom::Box2& rect) const;

 private:
  enum class Cell : char { kIn, kOut, kNearTrim };
  bool exact_contains(const geom::Vec2& uv) const { return exact_.classify(uv, tol_) != Containment::kOut; }
  RegionClassifier exact_{CsgTree2D{}};
  const CsgTree2D* region_ = nullptr;
  geom::Box2 box_;
  int n_ = 0;
  double tol_ = 0.0;
  std::vector<Cell> cells_;
};

}  // namespace brep::render
