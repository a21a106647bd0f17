#include "ssi/normal_cone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geom/detail/binomial.hpp"
#include "geom/detail/de_casteljau.hpp"

namespace brep::ssi {

namespace {

using geom::Vec3;
using geom::Vec4;
using geom::detail::binomial;

// A tensor-product Bernstein polynomial with coefficients of type T (a scalar or a 3-vector).
template <class T>
struct Bernstein {
  int p = 0, q = 0;
  std::vector<T> c;
  T& at(int i, int j) { return c[static_cast<std::size_t>(i * (q + 1) + j)]; }
  const T& at(int i, int j) const { return c[static_cast<std::size_t>(i * (q + 1) + j)]; }
};

template <class T>
Bernstein<T> zero_bernstein(int p, int q, const T& zero) {
  return {p, q, std::vector<T>(static_cast<std::size_t>((p + 1) * (q + 1)), zero)};
}

// The product f g in Bernstein form: B_i^a B_k^c = C(a,i) C(c,k) / C(a+c,i+k) B_{i+k}^{a+c}.
template <class R, class F, class G, class Op>
Bernstein<R> product(const Bernstein<F>& f, const Bernstein<G>& g, const R& zero, Op op) {
  Bernstein<R> h = zero_bernstein(f.p + g.p, f.q + g.q, zero);
  for (int i = 0; i <= f.p; ++i) {
    for (int j = 0; j <= f.q; ++j) {
      for (int k = 0; k <= g.p; ++k) {
        const double cu = binomial(f.p, i) * binomial(g.p, k) / binomial(h.p, i + k);
        for (int l = 0; l <= g.q; ++l) {
          const double cv = binomial(f.q, j) * binomial(g.q, l) / binomial(h.q, j + l);
          h.at(i + k, j + l) += (cu * cv) * op(f.at(i, j), g.at(k, l));
        }
      }
    }
  }
  return h;
}

// d/du (dir 0) or d/dv of a Bernstein polynomial on the unit square.
template <class T>
Bernstein<T> derivative(const Bernstein<T>& f, int dir) {
  const int p = dir == 0 ? f.p - 1 : f.p, q = dir == 0 ? f.q : f.q - 1;
  Bernstein<T> d{p, q, {}};
  d.c.reserve(static_cast<std::size_t>((p + 1) * (q + 1)));
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= q; ++j) {
      d.c.push_back(dir == 0 ? T(f.p * (f.at(i + 1, j) - f.at(i, j))) : T(f.q * (f.at(i, j + 1) - f.at(i, j))));
    }
  }
  return d;
}

template <class T>
void add_to(Bernstein<T>& sum, const Bernstein<T>& term) {
  for (std::size_t k = 0; k < sum.c.size(); ++k) sum.c[k] += term.c[k];
}

bool equal_weights(const geom::BezierPatch& patch) {
  const double w0 = patch.homogeneous_points().front()[3];
  return std::all_of(patch.homogeneous_points().begin(), patch.homogeneous_points().end(),
                     [&](const Vec4& h) { return h[3] == w0; });
}

const auto cross = [](const Vec3& a, const Vec3& b) -> Vec3 { return a.cross(b); };
const auto scale = [](double s, const Vec3& v) -> Vec3 { return s * v; };

// Coefficients this small against the largest count as zero when looking for a pole edge:
// a degenerate row built by rotating one point agrees to rounding, not exactly.
constexpr double kVanishing = 1e-12;

}  // namespace

NormalNumerator::NormalNumerator(const geom::BezierPatch& patch) {
  const int p = patch.degree_u(), q = patch.degree_v();
  Bernstein<Vec3> pos = zero_bernstein(p, q, Vec3(Vec3::Zero()));
  Bernstein<double> w = zero_bernstein(p, q, 0.0);
  const bool polynomial = equal_weights(patch);
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= q; ++j) {
      const Vec4& h = patch.homogeneous_point(i, j);
      pos.at(i, j) = polynomial ? Vec3(h.head<3>() / h[3]) : Vec3(h.head<3>());
      w.at(i, j) = h[3];
    }
  }
  const Bernstein<Vec3> pu = derivative(pos, 0), pv = derivative(pos, 1);
  Bernstein<Vec3> m = product(pu, pv, Vec3(Vec3::Zero()), cross);
  if (!polynomial) {
    m = product(w, m, Vec3(Vec3::Zero()), scale);
    add_to(m, product(derivative(w, 1), product(pos, pu, Vec3(Vec3::Zero()), cross), Vec3(Vec3::Zero()), scale));
    add_to(m, product(derivative(w, 0), product(pv, pos, Vec3(Vec3::Zero()), cross), Vec3(Vec3::Zero()), scale));
  }
  p_ = m.p;
  q_ = m.q;
  m_ = std::move(m.c);
  divide_vanishing_edges();
}

void NormalNumerator::divide_vanishing_edges() {
  double largest = 0.0;
  for (const Vec3& c : m_) largest = std::max(largest, c.norm());
  if (!(largest > 0.0)) return;
  const double zero = kVanishing * largest;
  auto at = [&](int i, int j) -> Vec3& { return m_[static_cast<std::size_t>(i * (q_ + 1) + j)]; };
  auto edge_vanishes = [&](int dir, int k) {
    const int count = dir == 0 ? q_ + 1 : p_ + 1;
    for (int l = 0; l < count; ++l) {
      if ((dir == 0 ? at(k, l) : at(l, k)).norm() > zero) return false;
    }
    return true;
  };
  // M = s M' on the edge s = 0: m'_k = m_(k+1) n / (k+1); M = (1 - s) M' on s = 1: m'_k = m_k n / (n - k).
  for (int dir = 0; dir < 2; ++dir) {
    for (int side = 0; side < 2; ++side) {
      for (int guard = 0; guard < geom::kMaxDegree * 3; ++guard) {
        const int n = dir == 0 ? p_ : q_;
        if (n == 0 || !edge_vanishes(dir, side == 0 ? 0 : n)) break;
        const int np = dir == 0 ? p_ - 1 : p_, nq = dir == 0 ? q_ : q_ - 1;
        std::vector<Vec3> reduced(static_cast<std::size_t>((np + 1) * (nq + 1)));
        for (int i = 0; i <= np; ++i) {
          for (int j = 0; j <= nq; ++j) {
            const int k = dir == 0 ? i : j;
            const double factor = side == 0 ? static_cast<double>(n) / (k + 1) : static_cast<double>(n) / (n - k);
            const int si = dir == 0 && side == 0 ? i + 1 : i, sj = dir == 1 && side == 0 ? j + 1 : j;
            reduced[static_cast<std::size_t>(i * (nq + 1) + j)] = factor * at(si, sj);
          }
        }
        p_ = np;
        q_ = nq;
        m_ = std::move(reduced);
      }
    }
  }
}

std::pair<NormalNumerator, NormalNumerator> NormalNumerator::split(geom::Direction d, double at) const {
  std::vector<Vec3> a(m_.size()), b(m_.size());
  const int nv = q_ + 1;
  if (d == geom::Direction::kU) {
    for (int j = 0; j < nv; ++j) {
      geom::detail::de_casteljau_split(&m_[static_cast<std::size_t>(j)], nv, p_, at, &a[static_cast<std::size_t>(j)],
                                       &b[static_cast<std::size_t>(j)]);
    }
  } else {
    for (int i = 0; i <= p_; ++i) {
      const auto row = static_cast<std::size_t>(i * nv);
      geom::detail::de_casteljau_split(&m_[row], 1, q_, at, &a[row], &b[row]);
    }
  }
  std::pair<NormalNumerator, NormalNumerator> halves{NormalNumerator(p_, q_, std::move(a)),
                                                     NormalNumerator(p_, q_, std::move(b))};
  halves.first.divide_vanishing_edges();
  halves.second.divide_vanishing_edges();
  return halves;
}

NormalCone NormalNumerator::cone() const { return geom::cone_of<3>(m_); }

bool cones_separated(const NormalCone& a, const NormalCone& b) { return geom::separated_as_lines(a, b); }

}  // namespace brep::ssi
