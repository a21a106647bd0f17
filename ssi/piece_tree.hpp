#pragma once
// The Bezier pieces of one surface as a lazily built binary tree: a piece is split once, along
// its longer side, and its halves are shared by every pair that needs them.

#include <array>
#include <vector>

#include "geom/bezier_patch.hpp"
#include "geom/bounding_box.hpp"
#include "ssi/normal_cone.hpp"

namespace brep::ssi {

struct Piece {
  geom::BezierPatch patch;
  NormalNumerator normals;
  NormalCone cone;
  geom::Box3 box;
  int depth = 0;
  std::array<int, 2> children{-1, -1};
};

class PieceTree {
 public:
  explicit PieceTree(const geom::NurbsSurface& surface);

  const std::vector<int>& roots() const { return roots_; }
  const Piece& piece(int i) const { return pieces_[static_cast<std::size_t>(i)]; }
  // The two halves of piece i (split on first use).
  std::array<int, 2> children(int i);

 private:
  int add(geom::BezierPatch patch, NormalNumerator normals, int depth);

  std::vector<Piece> pieces_;
  std::vector<int> roots_;
};

// How far the piece reaches along u and v: the longest control-polygon chord across it.
double extent(const geom::BezierPatch& patch, geom::Direction d);

}  // namespace brep::ssi
