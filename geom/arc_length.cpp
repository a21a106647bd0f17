#include "geom/arc_length.hpp"

#include <cmath>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/gauss_legendre.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom {

namespace {

template <int Dim>
double speed_integral(const NurbsCurve<Dim>& c, double a, double b) {
  const QuadratureRule rule = gauss_legendre(16);
  double sum = 0.0;
  typename NurbsCurve<Dim>::Point d[2];
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    c.derivatives(a + (b - a) * rule.nodes[i], 1, d);
    sum += rule.weights[i] * d[1].norm();
  }
  return sum * (b - a);
}

// Bisects until the two halves agree with the whole: the speed is smooth inside a span except
// near cusps, where the depth bound stops the work.
// `budget` bounds the bisections of the whole call.
template <int Dim>
double adaptive(const NurbsCurve<Dim>& c, double a, double b, double whole, double tol, int depth, int& budget) {
  const double m = 0.5 * (a + b);
  const double left = speed_integral(c, a, m);
  const double right = speed_integral(c, m, b);
  if (depth <= 0 || budget <= 0 || std::abs(left + right - whole) <= tol) return left + right;
  --budget;
  return adaptive(c, a, m, left, 0.5 * tol, depth - 1, budget) +
         adaptive(c, m, b, right, 0.5 * tol, depth - 1, budget);
}

}  // namespace

template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, double a, double b, const ArcLengthOptions& options) {
  if (!(a >= c.first_param() && b <= c.last_param() && a <= b)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("arc_length: [{}, {}] is not inside the domain [{}, {}]", a,
                                                         b, c.first_param(), c.last_param()));
  }
  std::vector<double> cuts{a};
  for (double k : interior_breaks(c.knots(), c.degree())) {
    if (k > a && k < b) cuts.push_back(k);
  }
  cuts.push_back(b);
  double total = 0.0;
  int budget = options.max_bisections;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double whole = speed_integral(c, cuts[i], cuts[i + 1]);
    total += adaptive(c, cuts[i], cuts[i + 1], whole, options.relative_tolerance * whole, options.max_depth, budget);
  }
  return total;
}

template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, const ArcLengthOptions& options) {
  return arc_length(c, c.first_param(), c.last_param(), options);
}

template double arc_length(const NurbsCurve<2>&, double, double, const ArcLengthOptions&);
template double arc_length(const NurbsCurve<3>&, double, double, const ArcLengthOptions&);
template double arc_length(const NurbsCurve<2>&, const ArcLengthOptions&);
template double arc_length(const NurbsCurve<3>&, const ArcLengthOptions&);

}  // namespace brep::geom
