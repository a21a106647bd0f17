#include "geom/bounds.hpp"

#include <algorithm>
#include <cmath>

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
  for (const auto& seg : bezier_segments(c)) out.push_back(control_box(seg));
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
  constexpr int kSamples = 16;  // per Bezier piece: one extreme per coordinate between two
  constexpr int kSearches = 80;  // golden sections: the bracket shrinks below rounding
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  Box<Dim> box;
  const std::vector<double> breaks = [&] {
    std::vector<double> b{c.first_param()};
    for (double k : interior_breaks(c.knots(), c.degree())) b.push_back(k);
    b.push_back(c.last_param());
    return b;
  }();
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    std::vector<double> t;
    std::vector<typename NurbsCurve<Dim>::Point> p;
    for (int i = 0; i <= kSamples; ++i) {
      t.push_back(breaks[s] + (breaks[s + 1] - breaks[s]) * i / kSamples);
      p.push_back(c.evaluate(t.back()));
      box.extend(p.back());
    }
    for (int axis = 0; axis < Dim; ++axis) {
      for (double sign : {1.0, -1.0}) {
        int best = 0;
        for (int i = 1; i <= kSamples; ++i) {
          if (sign * p[static_cast<std::size_t>(i)][axis] > sign * p[static_cast<std::size_t>(best)][axis]) best = i;
        }
        // Next to the best sample, on both sides (at a piece's end the extreme may still lie
        // just inside it).
        double lo = t[static_cast<std::size_t>(std::max(best - 1, 0))];
        double hi = t[static_cast<std::size_t>(std::min(best + 1, kSamples))];
        const auto height = [&](double x) { return sign * c.evaluate(x)[axis]; };
        for (int k = 0; k < kSearches && hi - lo > 0.0; ++k) {
          const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
          if (height(a) < height(b)) {
            lo = a;
          } else {
            hi = b;
          }
        }
        box.extend(c.evaluate(0.5 * (lo + hi)));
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
