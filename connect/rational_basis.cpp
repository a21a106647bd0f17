#include "connect/rational_basis.hpp"

#include "geom/knot_vector.hpp"

namespace brep::connect {

RationalBasis rational_basis(const geom::NurbsSurface& s, double u, double v) {
  RationalBasis r;
  rational_basis(s, u, v, r);
  return r;
}

void rational_basis(const geom::NurbsSurface& s, double u, double v, RationalBasis& r) {
  const int p = s.degree_u(), q = s.degree_v();
  const int su = geom::find_span(s.knots_u(), p, u);
  const int sv = geom::find_span(s.knots_v(), q, v);
  double nu[3 * (geom::kMaxDegree + 1)], nv[3 * (geom::kMaxDegree + 1)];
  geom::basis_derivatives(s.knots_u(), su, p, u, 2, nu);
  geom::basis_derivatives(s.knots_v(), sv, q, v, 2, nv);
  auto bu = [&](int k, int a) { return nu[k * (p + 1) + a]; };
  auto bv = [&](int k, int b) { return nv[k * (q + 1) + b]; };
  const std::size_t m = static_cast<std::size_t>((p + 1) * (q + 1));
  for (std::vector<double>* x : {&r.value, &r.u, &r.v, &r.uu, &r.uv, &r.vv}) x->resize(m);
  r.index.resize(m);
  // The homogeneous basis A_j = w_j N_j and its derivatives (in r's arrays for now), and W.
  double w0 = 0, wu = 0, wv = 0, wuu = 0, wuv = 0, wvv = 0;
  std::size_t k = 0;
  for (int a = 0; a <= p; ++a) {
    for (int b = 0; b <= q; ++b, ++k) {
      const int i = su - p + a, j = sv - q + b;
      const double w = s.weight(i, j);
      r.index[k] = i * s.count_v() + j;
      r.value[k] = w * bu(0, a) * bv(0, b);
      r.u[k] = w * bu(1, a) * bv(0, b);
      r.v[k] = w * bu(0, a) * bv(1, b);
      r.uu[k] = w * bu(2, a) * bv(0, b);
      r.uv[k] = w * bu(1, a) * bv(1, b);
      r.vv[k] = w * bu(0, a) * bv(2, b);
      w0 += r.value[k];
      wu += r.u[k];
      wv += r.v[k];
      wuu += r.uu[k];
      wuv += r.uv[k];
      wvv += r.vv[k];
    }
  }
  // Quotient rule for R = A / W, in place.
  for (k = 0; k < m; ++k) {
    const double rv0 = r.value[k] / w0;
    const double ru = (r.u[k] - rv0 * wu) / w0;
    const double rv1 = (r.v[k] - rv0 * wv) / w0;
    r.uu[k] = (r.uu[k] - 2 * ru * wu - rv0 * wuu) / w0;
    r.uv[k] = (r.uv[k] - ru * wv - rv1 * wu - rv0 * wuv) / w0;
    r.vv[k] = (r.vv[k] - 2 * rv1 * wv - rv0 * wvv) / w0;
    r.value[k] = rv0;
    r.u[k] = ru;
    r.v[k] = rv1;
  }
}

void rational_basis_values(const geom::NurbsSurface& s, double u, double v, RationalBasis& r) {
  const int p = s.degree_u(), q = s.degree_v();
  const int su = geom::find_span(s.knots_u(), p, u);
  const int sv = geom::find_span(s.knots_v(), q, v);
  double nu[geom::kMaxDegree + 1], nv[geom::kMaxDegree + 1];
  geom::basis_functions(s.knots_u(), su, p, u, nu);
  geom::basis_functions(s.knots_v(), sv, q, v, nv);
  const std::size_t m = static_cast<std::size_t>((p + 1) * (q + 1));
  r.index.resize(m);
  r.value.resize(m);
  double w0 = 0.0;
  std::size_t k = 0;
  for (int a = 0; a <= p; ++a) {
    for (int b = 0; b <= q; ++b, ++k) {
      const int i = su - p + a, j = sv - q + b;
      r.index[k] = i * s.count_v() + j;
      r.value[k] = s.weight(i, j) * nu[a] * nv[b];
      w0 += r.value[k];
    }
  }
  for (k = 0; k < m; ++k) r.value[k] /= w0;
}

}  // namespace brep::connect
