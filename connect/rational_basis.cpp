#include "connect/rational_basis.hpp"

#include "geom/knot_vector.hpp"

namespace brep::connect {

RationalBasis rational_basis(const geom::NurbsSurface& s, double u, double v) {
  const int p = s.degree_u(), q = s.degree_v();
  const int su = geom::find_span(s.knots_u(), p, u);
  const int sv = geom::find_span(s.knots_v(), q, v);
  std::vector<double> nu(static_cast<std::size_t>(3 * (p + 1))), nv(static_cast<std::size_t>(3 * (q + 1)));
  geom::basis_derivatives(s.knots_u(), su, p, u, 2, nu.data());
  geom::basis_derivatives(s.knots_v(), sv, q, v, 2, nv.data());
  auto bu = [&](int k, int a) { return nu[static_cast<std::size_t>(k * (p + 1) + a)]; };
  auto bv = [&](int k, int b) { return nv[static_cast<std::size_t>(k * (q + 1) + b)]; };
  RationalBasis r;
  const std::size_t m = static_cast<std::size_t>((p + 1) * (q + 1));
  r.index.reserve(m);
  // The homogeneous basis A_j = w_j N_j and its derivatives, then W = sum_j A_j.
  std::vector<double> a0, au, av, auu, auv, avv;
  double w0 = 0, wu = 0, wv = 0, wuu = 0, wuv = 0, wvv = 0;
  for (int a = 0; a <= p; ++a) {
    for (int b = 0; b <= q; ++b) {
      const int i = su - p + a, j = sv - q + b;
      const double w = s.weight(i, j);
      r.index.push_back(i * s.count_v() + j);
      a0.push_back(w * bu(0, a) * bv(0, b));
      au.push_back(w * bu(1, a) * bv(0, b));
      av.push_back(w * bu(0, a) * bv(1, b));
      auu.push_back(w * bu(2, a) * bv(0, b));
      auv.push_back(w * bu(1, a) * bv(1, b));
      avv.push_back(w * bu(0, a) * bv(2, b));
      w0 += a0.back();
      wu += au.back();
      wv += av.back();
      wuu += auu.back();
      wuv += auv.back();
      wvv += avv.back();
    }
  }
  // Quotient rule for R = A / W.
  for (std::size_t k = 0; k < m; ++k) {
    const double rv0 = a0[k] / w0;
    const double ru = (au[k] - rv0 * wu) / w0;
    const double rvv1 = (av[k] - rv0 * wv) / w0;
    r.value.push_back(rv0);
    r.u.push_back(ru);
    r.v.push_back(rvv1);
    r.uu.push_back((auu[k] - 2 * ru * wu - rv0 * wuu) / w0);
    r.uv.push_back((auv[k] - ru * wv - rvv1 * wu - rv0 * wuv) / w0);
    r.vv.push_back((avv[k] - 2 * rvv1 * wv - rv0 * wvv) / w0);
  }
  return r;
}

}  // namespace brep::connect
