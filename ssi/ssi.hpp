#pragma once
// Surface/surface intersection of two untrimmed NURBS surfaces over their whole domains: every
// branch (open ones ending on a domain boundary, closed loops however small), isolated tangent
// points, and the points where branches cross. The Boolean trims afterwards, so nothing here
// knows about trims.
//
// The algorithm (docs/design/ssi.md): Bezier pieces of both surfaces are paired and subdivided
// until each pair is "simple" by a normal-cone test, which proves that every intersection
// component inside the pair reaches the boundary of one of its pieces; the piece boundaries
// are intersected with the other piece to give start points on every branch; branches are
// marched with a Newton corrector onto both surfaces; pairs that never become simple shrink to
// tiny "contact" leaves where the distance's critical points give tangent and crossing points.

#include <cstdint>
#include <string>
#include <vector>

#include "base/budget.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::ssi {

using geom::Vec2;
using geom::Vec3;

// Lengths are fractions of the model size L, the diagonal of the union of both tight boxes;
// angles are in radians.
struct SsiOptions {
  double point_tolerance = 1e-10;  // every marched point this close to both surfaces
  double fit_tolerance = 1e-9;     // fitted curve and pcurves this close to the points' surfaces
  double chord_tolerance = 1e-3;   // sagitta of one marching step
  double max_turn = 0.1;           // tangent turn per marching step
  // Pairs whose normal cones are both narrower than this but still overlap are contact
  // leaves (tangencies, crossings, coincidence): searched for critical points, not split.
  double contact_cone = 0.05;
  // |n1 x n2| below which the surfaces count as tangent at a marched point.
  double tangent_sine = 1e-6;
  int max_depth = 40;        // subdivisions of one Bezier piece
  int max_pairs = 400000;    // piece pairs examined in all
  int max_points = 200000;   // points of one branch
  int max_newton = 12;       // corrector iterations per step
  int max_halvings = 40;     // step halvings before a marching error
  int max_refinements = 8;   // rounds of point insertion while fitting
  Budget budget;             // the caller's time and memory budget, checked by the pair search and marching
  // Surfaces within this distance of each other (model units, not a fraction of L) at a grid
  // of points on every knot span of both are one surface, coincident over both domains, though
  // their nets differ (concentric spheres a tenth of the Boolean's tolerance apart). 0: only
  // surfaces with the same net are.
  double coincidence_distance = 0.0;
  // Surfaces at a nearly constant distance beyond this (model units) where one faces the other
  // do not meet (coaxial cylinders ten tolerances apart, whose walls the search would subdivide
  // to the tolerance all over). Between coincidence_distance and this the pair is neither:
  // SsiResult::ambiguous_offset says so and the caller decides. 0: only coincidence is tested.
  double apart_distance = 0.0;
  // Whether coincident regions are found where they are not whole domains (planes in one
  // plane that overlap in part: SsiResult::regions to a resolution of 1e-3 L, thousands of
  // piece pairs along the region's border). Without, such planes give nothing at once.
  bool partial_regions = true;
};

enum PointFlag : std::uint8_t {
  kTangential = 1,   // the normals are parallel within tangent_sine here
  kOnBoundaryA = 2,  // on the boundary of A's domain
  kOnBoundaryB = 4,
};

struct SsiPoint {
  Vec3 point;  // the mean of A(ua, va) and B(ub, vb)
  Vec2 uv_a, uv_b;
  double sine = 0.0;  // |na x nb|: the sine of the angle between the surfaces
  std::uint8_t flags = 0;
};

enum class EndKind {
  kBoundary,  // on the boundary of A's or B's domain (a seam of a closed surface included)
  kContact,   // at a contact node (branches crossing, or a tangency ending the transversal part)
  kClosed,    // the branch is a closed loop
};

struct SsiBranch {
  std::vector<SsiPoint> points;  // in marching order; a closed branch does not repeat its first
  bool closed = false;
  EndKind start = EndKind::kBoundary, end = EndKind::kBoundary;
  int start_node = -1, end_node = -1;  // index into SsiResult::nodes for kContact ends
  // The branch whose end meets this one's start (end) on a seam of a closed surface: the two
  // continue each other in 3D (a circle cut by a seam joins itself). -1: none.
  int start_joins = -1, end_joins = -1;
  // One parameter t (3D chord length from the first point) for all three curves.
  // (Placeholders until fitted: intersect() always fits.)
  geom::NurbsCurve3 curve{1, {0.0, 0.0, 1.0, 1.0}, {Vec3::Zero(), Vec3::Zero()}};
  geom::NurbsCurve2 pcurve_a{1, {0.0, 0.0, 1.0, 1.0}, {Vec2::Zero(), Vec2::Zero()}};
  geom::NurbsCurve2 pcurve_b{1, {0.0, 0.0, 1.0, 1.0}, {Vec2::Zero(), Vec2::Zero()}};
  // Measured maxima in model units: the curve's distance to A and to B (the larger), and
  // |A(pcurve_a(t)) - curve(t)|, |B(pcurve_b(t)) - curve(t)|.
  double curve_deviation = 0.0, pcurve_a_deviation = 0.0, pcurve_b_deviation = 0.0;
  bool fit_converged = true;  // false: the deviations above exceed fit_tolerance * L
  // [first, last] point index of each run of tangential points.
  std::vector<std::pair<int, int>> tangential;
};

// A point where the surfaces touch with parallel normals.
struct SsiNode {
  enum class Kind { kTangentPoint, kCrossing, kTangentContact };
  SsiPoint at;
  Kind kind = Kind::kTangentPoint;
  std::vector<int> branches;  // branches ending here; none for an isolated tangent point
};

// Part of the domains where the surfaces coincide, as rectangles of A's and B's parameters
// (the union of the contact leaves found on it).
struct CoincidentRegion {
  std::vector<std::pair<Vec2, Vec2>> rectangles_a, rectangles_b;  // (min corner, max corner)
  bool same_orientation = true;  // the normals agree there
};

struct SsiStats {
  int pairs = 0;           // piece pairs examined
  int simple_pairs = 0;    // pairs proven simple by the cone test
  int contact_leaves = 0;  // pairs that shrank to the contact floor
  int seeds = 0;           // start points found
  int points = 0;          // marched points over all branches
};

struct SsiResult {
  std::vector<SsiBranch> branches;
  std::vector<SsiNode> nodes;
  std::vector<CoincidentRegion> regions;
  SsiStats stats;
  double model_size = 0.0;  // L
  // Where the surfaces lie at a nearly constant distance between coincidence_distance and
  // apart_distance: that distance (no branches are searched for). 0 otherwise.
  double ambiguous_offset = 0.0;
};

// Throws brep::Error naming the place (parameters on both surfaces) when a bound runs out.
SsiResult intersect(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const SsiOptions& options = {});

}  // namespace brep::ssi
