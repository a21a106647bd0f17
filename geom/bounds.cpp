#include "geom/bounds.hpp"

#include <algorithm>
#include <cmath>

#include "geom/bezier_polygon.hpp"
#include "geom/knot_vector.hpp"
#include "geom/splitting.hpp"

namespace brep::geom {

template <int Dim>
Box<Dim> control_box(const NurbsCurve<Dim>& c) {
  Box<Dim> box;
  for (int i = 0; i < c.size(); ++i) box.extend(c.control_point(i));
  return box;
}

Box3 control_box(const NurbsSurface& s) {
  Box3 box;
  for (const Vec4& h : s.homogeneous_points()) box.extend(Vec3(h.head<3>() / h[3]));
  return box;
}

template <int Dim>
std::vector<Box<Dim>> bezier_boxes(const NurbsCurve<Dim>& c) {
  std::vector<Box<Dim>> out;
  for (const BezierPolygon<Dim>& piece : bezier_polygons(c)) out.push_back(piece.box());
  return out;
}

std::vector<Box3> bezier_boxes(const NurbsSurface& s) {
  std::vector<Box3> out;
  for (const auto& patch : bezier_patches(s)) out.push_back(patch.control_box());
  return out;
}

template <int Dim>
Box<Dim> tight_box(const NurbsCurve<Dim>& c) {
  Box<Dim> box;
  for (const auto& b : bezier_boxes(c)) box.extend(b);
  return box;
}

Box3 tight_box(const NurbsSurface& s) {
  Box3 box;
  for (const auto& b : bezier_boxes(s)) box.extend(b);
  return box;
}

template <int Dim>
Box<Dim> extent_box(const NurbsCurve<Dim>& c) {
  constexpr int kSamples = 16;   // per Bezier piece: one extreme per coordinate between two
  constexpr int kSearches = 40;  // golden sections: the bracket shrinks by 1e-8, the value's
                                 // error (quadratic at an extreme) below rounding
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  // Bare polygons: no knot vectors to build and validate, no knot spans to find (de Casteljau).
  const std::vector<BezierPolygon<Dim>> pieces = bezier_polygons(c);
  Box<Dim> box;
  for (const BezierPolygon<Dim>& piece : pieces) {
    box.extend(piece.start());
    box.extend(piece.end());
  }
  for (const BezierPolygon<Dim>& piece : pieces) {
    // A piece lies in the convex hull of its control points: where they stay within the box
    // of every piece's ends (and the extremes found so far) along an axis, so does the piece.
    const Box<Dim> hull = piece.box();
    for (int axis = 0; axis < Dim; ++axis) {
      for (double sign : {1.0, -1.0}) {
        const double bound = sign > 0.0 ? hull.max[axis] : -hull.min[axis];
        const double reached = sign > 0.0 ? box.max[axis] : -box.min[axis];
        if (bound <= reached) continue;
        const auto height = [&](double s) { return sign * piece.evaluate(s)[axis]; };
        const double a = piece.first, b = piece.last;
        int best = 0;
        double highest = height(a);
        for (int i = 1; i <= kSamples; ++i) {
          const double h = height(a + (b - a) * i / kSamples);
          if (h > highest) best = i, highest = h;
        }
        // Next to the best sample on both sides: at an end the extreme may still lie inside.
        double lo = a + (b - a) * std::max(best - 1, 0) / kSamples;
        double hi = a + (b - a) * std::min(best + 1, kSamples) / kSamples;
        double l = hi - golden * (hi - lo), r = lo + golden * (hi - lo);
        double hl = height(l), hr = height(r);
        for (int k = 0; k < kSearches; ++k) {
          // Each section keeps one of the two inner points: one evaluation per step.
          if (hl < hr) {
            lo = l, l = r, hl = hr;
            r = lo + golden * (hi - lo), hr = height(r);
          } else {
            hi = r, r = l, hr = hl;
            l = hi - golden * (hi - lo), hl = height(l);
          }
        }
        box.extend(piece.evaluate(0.5 * (lo + hi)));
      }
    }
  }
  return box;
}

template Box<2> control_box(const NurbsCurve<2>&);
template Box<3> control_box(const NurbsCurve<3>&);
template std::vector<Box<2>> bezier_boxes(const NurbsCurve<2>&);
template std::vector<Box<3>> bezier_boxes(const NurbsCurve<3>&);
template Box<2> tight_box(const NurbsCurve<2>&);
template Box<3> tight_box(const NurbsCurve<3>&);
template Box<2> extent_box(const NurbsCurve<2>&);
template Box<3> extent_box(const NurbsCurve<3>&);

}  // namespace brep::geom
