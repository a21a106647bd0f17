#pragma once
// Trimming a surface by curves the user draws in its parameter domain, without a set
// operation (the end of the trimmed-NURBS seed's section 6): closed 2D curves, each named an
// island (kept inside) or a lake (removed inside), become the surface's 2D CSG tree.

#include <span>
#include <vector>

#include "brep/solid.hpp"
#include "brep/trimmed_patch.hpp"

namespace brep {

enum class TrimRole { kIsland, kLake };

struct UserTrimCurve {
  geom::NurbsCurve2 curve;  // closed; either orientation
  TrimRole role = TrimRole::kIsland;
};

// Closed curves to draw with: a polygon through the points (the last joins the first), the
// closed C2 cubic through them (centripetal parameters), a circle. Throws brep::Error for fewer
// than three points or a radius that is not positive.
geom::NurbsCurve2 closed_polygon(std::span<const geom::Vec2> points);
geom::NurbsCurve2 closed_spline(std::span<const geom::Vec2> points);
geom::NurbsCurve2 circle_curve(const geom::Vec2& center, double radius);

// The surface trimmed to the islands minus the lakes: each curve oriented by the handedness
// rule for its role, nested into a CSG tree (islands inside lakes inside islands, any depth).
// `tol` is the parametric tolerance for closure and crossings. Throws brep::Error naming the
// curve (its index in `curves`) when it is not closed, encloses no area, leaves the surface's
// domain or crosses itself, and naming both when two cross or when the roles contradict the
// nesting (a lake outside every island, an island directly inside an island).
TrimmedPatch trim_surface(const geom::NurbsSurface& surface, const std::vector<UserTrimCurve>& curves, double tol);

// A trimmed patch as a one-face open shell, its loops linked into edges.
Solid single_face_shell(TrimmedPatch patch, double tol);

}  // namespace brep
