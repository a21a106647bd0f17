#include "io_step/shell_nesting.hpp"

#include <algorithm>
#include <vector>

#include <BRep_Tool.hxx>
#include <Geom_Curve.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <gp_Lin.hxx>

namespace brep::io {

std::optional<NestingPoint> nesting_point(const TopoDS_Shape& shell) {
  for (TopExp_Explorer e(shell, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    if (BRep_Tool::Degenerated(edge)) continue;
    Standard_Real f, l;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(edge, f, l);
    if (c.IsNull()) return std::nullopt;
    constexpr double kBRepCheckParameter = 0.43213918;  // BRepCheck_Solid's own
    return NestingPoint{.point = c->Value((1.0 - kBRepCheckParameter) * f + kBRepCheckParameter * l),
                        .tolerance = BRep_Tool::Tolerance(edge)};
  }
  return std::nullopt;
}

namespace {

// Directions of the rays that judge a point's side of a shell again: none along an axis (the
// faces of boxes and the axes of primitives run along them).
constexpr double kRayDirections[][3] = {{0.3, 0.5, 0.8},     {-0.6, 0.2, 0.77}, {0.1, -0.9, 0.4},  {0.83, -0.31, -0.46},
                                        {-0.27, -0.64, -0.72}, {0.58, 0.71, -0.39}, {-0.91, 0.35, 0.21}};
// Rays needed to agree, of those that cross the shell cleanly (not at an edge, not tangent).
constexpr int kAgreeingRays = 5;

// Whether p lies inside the closed shell, by the parity of crossings of rays from it in seven
// directions; nullopt where fewer than five cross cleanly (not at an edge, not tangent) or they
// disagree.
std::optional<bool> inside_by_rays(const TopoDS_Shape& shell, const gp_Pnt& p, double tol) {
  IntCurvesFace_ShapeIntersector rays;
  rays.Load(shell, tol);
  int inside = 0, outside = 0;
  for (const auto& d : kRayDirections) {
    rays.Perform(gp_Lin(p, gp_Dir(d[0], d[1], d[2])), 0.0, RealLast());
    if (!rays.IsDone()) continue;
    std::vector<double> at;
    bool clean = true;
    for (int i = 1; i <= rays.NbPnt(); ++i) {
      clean = clean && rays.Transition(i) != IntCurveSurface_Tangent && rays.WParameter(i) > 10.0 * tol;
      at.push_back(rays.WParameter(i));
    }
    std::sort(at.begin(), at.end());
    // Two hits at one place: the ray passes through an edge, counted once per face.
    for (std::size_t i = 1; i < at.size(); ++i) clean = clean && at[i] - at[i - 1] > 10.0 * tol;
    if (clean) ++(at.size() % 2 == 1 ? inside : outside);
  }
  if (inside >= kAgreeingRays && outside == 0) return true;
  if (outside >= kAgreeingRays && inside == 0) return false;
  return std::nullopt;
}

}  // namespace

bool in_shell_solid_by_rays(const TopoDS_Shape& shell, bool hole, const NestingPoint& p) {
  const std::optional<bool> inside = inside_by_rays(shell, p.point, p.tolerance);
  return inside && *inside != hole;
}

}  // namespace brep::io
