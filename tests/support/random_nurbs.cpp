#include "tests/support/random_nurbs.hpp"

#include <algorithm>

namespace brep::test {

std::vector<double> random_knots(Rng& rng, int degree, int count, int max_multiplicity, double a, double b) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int interior = count - degree - 1;
  std::vector<double> inner;
  while (static_cast<int>(inner.size()) < interior) {
    const double k = a + (b - a) * (0.05 + 0.9 * unit(rng));
    const int cap = std::min({max_multiplicity, degree, interior - static_cast<int>(inner.size())});
    const int mult = 1 + static_cast<int>(unit(rng) * cap) % cap;
    inner.insert(inner.end(), static_cast<std::size_t>(mult), k);
  }
  std::sort(inner.begin(), inner.end());
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), a);
  knots.insert(knots.end(), inner.begin(), inner.end());
  knots.insert(knots.end(), static_cast<std::size_t>(degree + 1), b);
  return knots;
}

template <int Dim>
geom::NurbsCurve<Dim> random_curve(Rng& rng, int degree, int count, bool rational, int max_multiplicity) {
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> weight(0.3, 3.0);
  std::vector<typename geom::NurbsCurve<Dim>::Point> points(static_cast<std::size_t>(count));
  std::vector<double> weights;
  for (auto& p : points) {
    for (int d = 0; d < Dim; ++d) p[d] = coord(rng);
    if (rational) weights.push_back(weight(rng));
  }
  return geom::NurbsCurve<Dim>(degree, random_knots(rng, degree, count, max_multiplicity), std::move(points),
                               std::move(weights));
}

geom::NurbsSurface random_surface(Rng& rng, int degree_u, int degree_v, int count_u, int count_v, bool rational,
                                  int max_multiplicity) {
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_real_distribution<double> weight(0.3, 3.0);
  std::vector<geom::Vec3> points;
  std::vector<double> weights;
  for (int i = 0; i < count_u * count_v; ++i) {
    points.emplace_back(coord(rng), coord(rng), coord(rng));
    if (rational) weights.push_back(weight(rng));
  }
  return geom::NurbsSurface(degree_u, degree_v, random_knots(rng, degree_u, count_u, max_multiplicity),
                            random_knots(rng, degree_v, count_v, max_multiplicity), count_u, count_v, points,
                            weights);
}

template geom::NurbsCurve<2> random_curve<2>(Rng&, int, int, bool, int);
template geom::NurbsCurve<3> random_curve<3>(Rng&, int, int, bool, int);

}  // namespace brep::test
