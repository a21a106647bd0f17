#pragma once
// Intersections of two planar NURBS curves (trim curves, pcurves): every crossing, tangential
// touches, and stretches where the curves coincide.
//
// The curves' Bezier segments are paired and split while their boxes overlap. A pair whose
// tangent cones (hodograph directions, as lines) are separated crosses at most once (two
// crossings would give both a tangent parallel to the chord between them): Newton finds it.
// Pairs whose cones stay together shrink until they lie on each other (an overlap) or reach
// the tolerance (a tangential touch, kept where the distance is within the tolerance).

#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

struct CurveIntersectionOptions {
  double tolerance = 1e-9;  // distance (model units) below which the curves meet
  int max_depth = 60;       // subdivisions of one segment
  int max_pairs = 200000;   // segment pairs examined in all
  // When the pair budget runs out: false, throw brep::Error; true, return nothing but
  // CurveIntersections::exhausted (curves that run about the tolerance apart for a stretch
  // keep splitting: the caller may take that for neither meeting nor apart).
  bool report_exhaustion = false;
};

struct CurveCrossing {
  double ta = 0.0, tb = 0.0;  // parameters on a and b
  Vec2 point;
  bool tangent = false;  // the curves touch (or cross) with parallel tangents here
};

// The curves coincide for ta in [ta0, ta1] and tb between tb0 (at ta0) and tb1 (at ta1).
struct CurveOverlap {
  double ta0 = 0.0, ta1 = 0.0, tb0 = 0.0, tb1 = 0.0;
};

struct CurveIntersections {
  std::vector<CurveCrossing> crossings;  // by ta, none inside an overlap
  std::vector<CurveOverlap> overlaps;    // by ta0
  bool exhausted = false;                // the pair budget ran out (report_exhaustion only)
};

// Throws brep::Error when the pair budget runs out, unless told to report it.
CurveIntersections intersect(const NurbsCurve2& a, const NurbsCurve2& b, const CurveIntersectionOptions& options = {});

}  // namespace brep::geom
