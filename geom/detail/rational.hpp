#pragma once
// Internal: derivatives of a rational entity from those of its homogeneous form, by the
// quotient rule (The NURBS Book, A4.2 and A4.4), written once for curves and surfaces.

#include "geom/detail/binomial.hpp"

namespace brep::geom::detail {

// a[k] are the first Dim coordinates, w[k] the weight of the k-th homogeneous derivative.
template <class Point, class WeightedPoint>
void rational_curve_derivatives(const WeightedPoint* aw, int dim, int order, Point* out) {
  for (int k = 0; k <= order; ++k) {
    Point v = aw[k].head(dim);
    for (int i = 1; i <= k; ++i) v -= binomial(k, i) * aw[i][dim] * out[k - i];
    out[k] = v / aw[0][dim];
  }
}

// skl[k][l]: homogeneous mixed derivatives d^(k+l)/du^k dv^l (Vec4), k + l <= order.
template <int N, class Vec3T, class Vec4T>
void rational_surface_derivatives(const Vec4T (&skl)[N][N], int order, Vec3T (&out)[N][N]) {
  for (int k = 0; k <= order; ++k) {
    for (int l = 0; l <= order - k; ++l) {
      Vec3T v = skl[k][l].template head<3>();
      for (int j = 1; j <= l; ++j) v -= binomial(l, j) * skl[0][j][3] * out[k][l - j];
      for (int i = 1; i <= k; ++i) {
        v -= binomial(k, i) * skl[i][0][3] * out[k - i][l];
        Vec3T v2 = Vec3T::Zero();
        for (int j = 1; j <= l; ++j) v2 += binomial(l, j) * skl[i][j][3] * out[k - i][l - j];
        v -= binomial(k, i) * v2;
      }
      out[k][l] = v / skl[0][0][3];
    }
  }
}

}  // namespace brep::geom::detail
