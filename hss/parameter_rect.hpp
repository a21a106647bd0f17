#pragma once
// An axis-aligned rectangle [u0, u1] x [v0, v1] of a surface's parameter domain: the shape of
// every level of a hierarchical spline surface.

#include <string>

#include "geom/vec.hpp"

namespace brep::hss {

struct ParameterRect {
  double u0 = 0.0, u1 = 1.0, v0 = 0.0, v1 = 1.0;

  double width() const { return u1 - u0; }
  double height() const { return v1 - v0; }
  double area() const { return width() * height(); }
  // Closed containment: r may touch the sides.
  bool contains(const ParameterRect& r) const { return r.u0 >= u0 && r.u1 <= u1 && r.v0 >= v0 && r.v1 <= v1; }
  bool contains(const geom::Vec2& p) const { return p.x() >= u0 && p.x() <= u1 && p.y() >= v0 && p.y() <= v1; }
  // Whether the interiors meet (rectangles sharing only a side or a corner do not overlap).
  bool overlaps(const ParameterRect& r) const { return r.u0 < u1 && u0 < r.u1 && r.v0 < v1 && v0 < r.v1; }
  std::string to_string() const;
};

}  // namespace brep::hss
