#pragma once
// The trimmed region of a patch as a 2D CSG tree of islands minus lakes (the seed's
// definition 3): T = U_i (R_i - U_j S_ij), nested to any depth (islands inside lakes inside
// islands). Loops are stored oriented by the handedness rule: islands counter-clockwise,
// lakes clockwise, so that the region is on the left of every loop.

#include <string>
#include <vector>

#include "brep/trim_loop.hpp"

namespace brep {

enum class Containment { kIn, kOn, kOut };

struct CsgNode {
  TrimLoop loop;
  int parent = -1;  // the smallest loop enclosing this one, or -1 at the top
  int depth = 0;    // how many loops enclose it: even for islands, odd for lakes
  std::vector<int> children;
  bool island() const { return depth % 2 == 0; }
};

class CsgTree2D {
 public:
  CsgTree2D() = default;

  // From loops oriented by the handedness rule: a counter-clockwise loop is an island, a
  // clockwise one a lake. Throws brep::Error naming the loops when two cross or when the
  // orientations do not alternate with the nesting (a lake outside every island, an island
  // directly inside an island).
  static CsgTree2D from_handedness(std::vector<TrimLoop> loops, double tol);
  // From loops under the odd-winding rule: orientation is ignored, a point is kept when an
  // odd number of loops encloses it; the loops are re-oriented to the handedness rule.
  static CsgTree2D from_odd_winding(std::vector<TrimLoop> loops, double tol);

  const std::vector<CsgNode>& nodes() const { return nodes_; }
  std::vector<CsgNode>& nodes() { return nodes_; }
  int size() const { return static_cast<int>(nodes_.size()); }
  const TrimLoop& loop(int i) const { return nodes_[static_cast<std::size_t>(i)].loop; }

  // In, On (within `tol` of a loop) or Out of the trimmed region.
  Containment classify(const geom::Vec2& uv, double tol) const;
  // Area of the trimmed region in the parameter domain.
  double area() const;

 private:
  static std::vector<CsgNode> nest(std::vector<TrimLoop> loops, double tol);
  std::vector<CsgNode> nodes_;
};

// CsgTree2D::classify for many points against one region: each loop's Bezier pieces are made
// once (the tree makes them on every query). Keeps no reference to the tree.
class RegionClassifier {
 public:
  explicit RegionClassifier(const CsgTree2D& region);
  Containment classify(const geom::Vec2& uv, double tol) const;

 private:
  struct Loop {
    geom::Box2 box;
    std::vector<geom::BezierPolygon2> pieces;
  };
  std::vector<Loop> loops_;
};

}  // namespace brep
