#pragma once
// Nearest trimmed hits of rays on a model's exact surfaces, for pictures. After Sweeney and
// Bartels (the seed's section 4): every Bezier piece is refined until its control net lies
// within a flatness bound of the bilinear patch through its corners (which are surface points);
// the ray meets those leaves (two triangles each, in a bounding-volume hierarchy walked front to
// back), Newton on the exact surface polishes each candidate, and the 2D PMC of the hit in the
// patch's trimmed region decides whether it counts. No tessellation: the leaves only seed Newton.

#include <optional>
#include <vector>

#include "brep/solid.hpp"
#include "geom/bezier_patch.hpp"
#include "pmc/ray.hpp"
#include "render/trim_grid.hpp"

namespace brep::render {

struct SceneHit {
  double t = 0.0;
  int face = -1;         // numbered over the model: solids' patches, then open shells'
  geom::Vec2 uv;
  geom::Vec3 point;
  geom::Vec3 normal;     // the exact outward normal
};

class RayScene {
 public:
  // `flatness`: how far (model units) a leaf may stray from the surface; sub-pixel for
  // pictures. Keeps a reference to `model`, which must outlive the scene.
  RayScene(const Model& model, double flatness);

  std::optional<SceneHit> nearest(const pmc::Ray& ray, double t_min = 0.0) const;
  const geom::Box3& bounds() const { return bounds_; }
  int face_count() const { return static_cast<int>(faces_.size()); }
  int leaf_count() const { return static_cast<int>(leaves_.size()); }

 private:
  struct Face {
    const TrimmedPatch* patch;
    TrimGrid trims;
  };
  struct Leaf {
    int face;
    geom::Vec3 p00, p10, p01, p11;
    double u0, u1, v0, v1;
  };
  struct Node {
    geom::Box3 box;
    int left = -1, right = -1;  // children, or -1 for a leaf node
    int first = 0, count = 0;   // leaves order_[first, first + count)
  };
  void add_leaves(int face, const geom::BezierPatch& piece, double flatness, int depth);
  int build(int first, int count);
  bool hit_leaf(const Leaf& leaf, const pmc::Ray& ray, double t_min, double& best, SceneHit& out) const;

  std::vector<Face> faces_;
  std::vector<Leaf> leaves_;
  std::vector<geom::Box3> leaf_boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  geom::Box3 bounds_;
};

}  // namespace brep::render
