#pragma once
// Internal: de Casteljau subdivision of one Bezier control polygon, read and written with a
// stride so that rows and columns of a patch net use the same code.

#include "geom/knot_vector.hpp"

namespace brep::geom::detail {

// Splits the degree-n polygon in[0], in[stride], ... at t in [0, 1] into left and right
// polygons (written with the same stride). `in` may alias neither output.
template <class P>
void de_casteljau_split(const P* in, int stride, int degree, double t, P* left, P* right) {
  P work[kMaxDegree + 1];
  for (int i = 0; i <= degree; ++i) work[i] = in[i * stride];
  left[0] = work[0];
  right[degree * stride] = work[degree];
  for (int r = 1; r <= degree; ++r) {
    for (int i = 0; i <= degree - r; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
    left[r * stride] = work[0];
    right[(degree - r) * stride] = work[degree - r];
  }
}

// The point of the polygon at t in [0, 1].
template <class P>
P de_casteljau_point(const P* in, int stride, int degree, double t) {
  P work[kMaxDegree + 1];
  for (int i = 0; i <= degree; ++i) work[i] = in[i * stride];
  for (int r = 1; r <= degree; ++r) {
    for (int i = 0; i <= degree - r; ++i) work[i] = (1.0 - t) * work[i] + t * work[i + 1];
  }
  return work[0];
}

}  // namespace brep::geom::detail
