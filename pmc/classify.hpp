#pragma once
// Point membership classification of points against a solid: In, On (within the tolerance of
// its boundary) or Out. A ray from the point is cast through the solid's patches (their
// Bezier pieces under a box tree, built once); the parity of the hits that fall inside the
// patches' trimmed regions decides. A ray that grazes a patch, or hits within tolerance of a
// trim boundary (an edge or a vertex), is cast again in another direction.

#include <span>
#include <vector>

#include "brep/csg_tree.hpp"
#include "brep/solid.hpp"
#include "pmc/box_tree.hpp"
#include "pmc/ray_patch.hpp"

namespace brep::pmc {

struct ClassifyOptions {
  double tolerance = Tolerance{}.linear;  // "On" within this distance of the boundary
  int max_rays = 16;                      // directions tried before the least doubtful ray decides
  double grazing = 1e-3;                  // see RayPatchOptions
};

class SolidClassifier {
 public:
  // Keeps a reference to `solid`, which must outlive the classifier.
  SolidClassifier(const Solid& solid, const ClassifyOptions& options = {});

  Containment classify(const geom::Vec3& p) const;
  // In order; `threads`: 0 for all cores, 1 for this thread only.
  std::vector<Containment> classify(std::span<const geom::Vec3> points, int threads = 0) const;

  // The hits of the line through the solid's untrimmed surfaces that fall in the trimmed
  // regions, sorted by t, with the patch index of each (for tests and ray tracing).
  struct TrimmedHit {
    RayHit hit;
    int patch = -1;
    Containment region = Containment::kOut;  // In, or On the trim boundary
  };
  std::vector<TrimmedHit> trimmed_hits(const Ray& ray, double t_min) const;

 private:
  struct Piece {
    geom::BezierPatch bezier;
    int patch;
  };
  bool near_boundary(const geom::Vec3& p) const;
  const Solid& solid_;
  ClassifyOptions options_;
  std::vector<Piece> pieces_;
  std::vector<double> uv_tolerance_;  // per patch
  std::vector<RegionClassifier> regions_;  // per patch: the 2D PMC of its trimmed region
  BoxTree tree_;     // the pieces, for rays
  BoxTree shell_;    // flat sub-pieces, for the near-boundary test
  struct ShellPiece {
    int patch;
    double u0, u1, v0, v1;
  };
  std::vector<ShellPiece> shell_pieces_;
  geom::Box3 bounds_;
  static constexpr double kShellFlatness = 0.01;  // of the solid's diagonal
  static constexpr int kShellDepth = 16;
};

// One-off: builds the classifier for one point.
Containment classify(const Solid& solid, const geom::Vec3& p, const ClassifyOptions& options = {});

}  // namespace brep::pmc
