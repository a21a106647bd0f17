#pragma once
// A closed chain of trim segments in a patch's parameter domain. The handedness rule orients
// it: the kept region lies on its left (outer loops counter-clockwise, inner clockwise).
// Queries follow the curves themselves, never a polyline.

#include <optional>
#include <span>
#include <vector>

#include "brep/trim_segment.hpp"
#include "geom/bezier_polygon.hpp"
#include "geom/bounding_box.hpp"

namespace brep {

class TrimLoop {
 public:
  TrimLoop() = default;
  explicit TrimLoop(std::vector<TrimSegment> segments);

  const std::vector<TrimSegment>& segments() const { return segments_; }
  std::vector<TrimSegment>& segments() { return segments_; }
  int size() const { return static_cast<int>(segments_.size()); }

  // Largest distance in the domain between a segment's end and the next one's start.
  double closure_gap() const;
  // The area enclosed, positive for a counter-clockwise loop (Green's theorem on the curves).
  double signed_area() const;
  bool counter_clockwise() const { return signed_area() > 0.0; }
  // The same loop traversed the other way (each curve reversed, edges kept).
  TrimLoop reversed() const;
  // Box of the segments' control points: it holds the loop.
  geom::Box2 bounds() const;

  // How many times the loop winds around p (counter-clockwise positive), or nullopt when p
  // lies within `tol` of the loop, where no answer is stable. Exact: a Bezier piece whose box
  // keeps clear of p winds around it as its chord does (the box is convex), so the answer is
  // that of a polygon of chords; pieces whose box holds p are subdivided.
  std::optional<int> winding_number(const geom::Vec2& p, double tol) const;
  // The same over the loop's Bezier pieces, for many points against one loop.
  std::vector<geom::BezierPolygon2> bezier_pieces() const;
  static std::optional<int> winding_number(std::span<const geom::BezierPolygon2> pieces, const geom::Vec2& p,
                                           double tol);
  // Distance from p to the loop.
  double distance(const geom::Vec2& p) const;
  // A few points on the loop, spread along every Bezier piece (for nesting and crossing tests).
  std::vector<geom::Vec2> sample_points(int per_piece) const;

 private:
  std::vector<TrimSegment> segments_;
};

}  // namespace brep
