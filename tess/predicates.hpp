#pragma once
// Exact orientation and in-circle tests for points in the plane (after Shewchuk): a floating
// point evaluation with an error bound answers almost always; when the bound cannot decide,
// the determinant is evaluated exactly in expansion arithmetic. Exact signs keep the
// triangulation consistent on the many cocircular and collinear points of parameter grids.

#include "geom/vec.hpp"

namespace brep::tess {

// > 0 when a, b, c turn counter-clockwise, < 0 clockwise, 0 when collinear (exactly).
int orient(const geom::Vec2& a, const geom::Vec2& b, const geom::Vec2& c);
// > 0 when d lies inside the circle through the counter-clockwise a, b, c, < 0 outside,
// 0 on it (exactly).
int in_circle(const geom::Vec2& a, const geom::Vec2& b, const geom::Vec2& c, const geom::Vec2& d);

}  // namespace brep::tess
