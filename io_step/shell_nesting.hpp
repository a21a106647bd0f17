#pragma once
// How OCCT's BRepCheck_Solid nests a solid's closed shells, and rays to judge the same again.
// That check classifies one point of each later shell (its first non-degenerate edge's, at
// 0.43213918 of the range) against each earlier shell with BRepClass3d_SolidClassifier, which
// misjudges a point now and then (stress seed 26 case 43: a void's point taken for outside the
// outer shell, which every ray from it crosses once). The export starts such a void at another
// face, and the oracle sets the verdict aside where rays confirm every nesting. OCCT types:
// io_step only.

#include <optional>

#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>

namespace brep::io {

// The point BRepCheck_Solid tests a shell by, and its edge's tolerance; nullopt for a shell
// without a non-degenerate edge with a 3D curve.
struct NestingPoint {
  gp_Pnt point;
  double tolerance = 0.0;
};
std::optional<NestingPoint> nesting_point(const TopoDS_Shape& shell);

// Whether rays confirm that p lies in the solid the closed shell bounds: inside it, or outside
// it for a hole's shell (`hole`: the infinite point classifies IN), by the parity of crossings
// of rays from p in seven directions. False where fewer than five cross cleanly (not at an edge,
// not tangent) or they disagree.
bool in_shell_solid_by_rays(const TopoDS_Shape& shell, bool hole, const NestingPoint& p);

}  // namespace brep::io
