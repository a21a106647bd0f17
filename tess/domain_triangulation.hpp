#pragma once
// A constrained Delaunay triangulation of points in a plane: the parameter domain of one patch
// (scaled so that its metric is nearly isotropic). Points are inserted one at a time (walk,
// split, Lawson flips); constraint segments are recovered by flips (Sloan); triangles are
// marked inside or outside from the constraints' orientation (region on the left); inside
// triangles are refined by inserting points into them or onto their free edges. Predicates are
// exact, every loop is bounded, and failures come back as status values, not exceptions.

#include <array>
#include <utility>
#include <vector>

#include "geom/bounding_box.hpp"
#include "geom/vec.hpp"

namespace brep::tess {

class DomainTriangulation {
 public:
  struct Triangle {
    std::array<int, 3> v{};              // counter-clockwise
    std::array<int, 3> n{-1, -1, -1};    // n[i]: the neighbour across the edge opposite v[i]
    std::array<bool, 3> fixed{};         // the edge opposite v[i] is a constraint
    bool inside = false;
  };
  struct Location {
    int triangle = -1;  // -1: outside the triangulation
    int edge = -1;      // the point lies on the edge opposite v[edge], or -1
    int vertex = -1;    // the point coincides with this vertex, or -1
  };

  // Three enclosing vertices (indices 0, 1, 2) far outside `bounds`.
  explicit DomainTriangulation(const geom::Box2& bounds);

  int vertex_count() const { return static_cast<int>(points_.size()); }
  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  const geom::Vec2& point(int v) const { return points_[static_cast<std::size_t>(v)]; }
  const Triangle& triangle(int t) const { return triangles_[static_cast<std::size_t>(t)]; }
  // Whether v is one of the three enclosing vertices.
  static bool is_frame_vertex(int v) { return v < 3; }

  // The triangle holding p, walking from `hint` (any triangle).
  Location locate(const geom::Vec2& p, int hint = 0) const;
  // Inserts p and restores the (constrained) Delaunay property; returns its vertex, an
  // existing one when p coincides with it, or -1 when p lies on a constraint or outside.
  int insert(const geom::Vec2& p, int hint = 0);
  int insert_at(const geom::Vec2& p, const Location& where);

  enum class ConstraintStatus { kOk, kCrossesConstraint, kNotRecovered };
  // Makes the segment a-b an edge that no flip removes; a vertex exactly on it splits it.
  // The region is on the left of a -> b.
  ConstraintStatus constrain(int a, int b);
  // After kCrossesConstraint: the constraint edge that was in the way.
  std::array<int, 2> crossed_constraint() const { return crossed_; }
  // Marks triangles inside (left of the constraints) by flooding from the constraints across
  // free edges; false when the flood reaches a triangle from both sides (crossing loops).
  bool mark_inside();

  // The triangle to start walks from after the last change.
  int last_triangle() const { return last_; }
  // The triangles created or changed since the last call (refinement re-checks them).
  std::vector<int> take_touched() { return std::exchange(touched_, {}); }

 private:
  int add_triangle(const Triangle& t);
  void set(int t, const Triangle& tri);
  void replace_neighbour(int t, int old_neighbour, int new_neighbour);
  int edge_index(int t, int neighbour) const;
  // The triangle and edge index of the edge a-b (a then b counter-clockwise in it), or {-1,-1}.
  std::array<int, 2> find_edge(int a, int b) const;
  // Flips the edge opposite v[i] of t; afterwards both triangles start with t's old v[i].
  void flip(int t, int i);
  bool convex_quad(int t, int i) const;
  void legalize(int t);
  int split_triangle(int t, int p);
  int split_edge(int t, int i, int p);
  ConstraintStatus constrain_recursive(int a, int b, int depth);
  void restore_delaunay(std::vector<std::array<int, 2>>& edges, int a, int b);

  std::vector<geom::Vec2> points_;
  std::vector<Triangle> triangles_;
  std::vector<int> vertex_triangle_;  // one triangle holding each vertex
  std::vector<std::array<int, 2>> constraints_;  // directed, region on the left
  std::vector<std::array<int, 2>> legalize_stack_;
  std::vector<int> touched_;
  std::array<int, 2> crossed_{-1, -1};
  int last_ = 0;
};

}  // namespace brep::tess
