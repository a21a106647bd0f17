#pragma once
// Internal: de Casteljau subdivision of one Bezier control polygon, read and written with a
// stride so that rows and columns of a patch net use the same code.

#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

// Splits the degree-n polygon in[0], in[stride], ... at t in [0, 1] into left and right
// polygons (written with the same stride). `in` may alias neither output. The triangle is
// computed in place in `right`: after level r, right[i] holds level r's point i for
// i <= n - r, and the points past it are already the right polygon's.
template <class P>
void de_casteljau_split(const P* in, int stride, int degree, double t, P* left, P* right) {
  for (int i = 0; i <= degree; ++i) right[i * stride] = in[i * stride];
  left[0] = right[0];
  for (int r = 1; r <= degree; ++r) {
    for (int i = 0; i <= degree - r; ++i) {
      right[i * stride] = (1.0 - t) * right[i * stride] + t * right[(i + 1) * stride];
    }
    left[r * stride] = right[0];
  }
}

// The point of the polygon at t in [0, 1] (fixed-size point types).
template <class P>
P de_casteljau_point(const P* in, int stride, int degree, double t) {
  P work[kMaxDegree + 1];
  for (P& w : work) w.setZero();  // only degree + 1 are used; zeroing keeps GCC's analysis quiet
  for (int i = 0; i <= degree; ++i) work[i] = in[i * stride];
  for (int r = 1; r <= degree; ++r) {
    for (int i = 0; i <= degree - r; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
  }
  return work[0];
}

}  // namespace brep::geom::detail
