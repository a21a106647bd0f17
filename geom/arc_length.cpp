#include "geom/arc_length.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/knot_vector.hpp"

namespace brep::geom {

template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, double a, double b, const QuadratureOptions& options) {
  if (!(a >= c.first_param() && b <= c.last_param() && a <= b)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("arc_length: [{}, {}] is not inside the domain [{}, {}]", a,
                                                         b, c.first_param(), c.last_param()));
  }
  // The speed is smooth inside a knot span: integrate span by span.
  std::vector<double> cuts{a};
  for (double k : interior_breaks(c.knots(), c.degree())) {
    if (k > a && k < b) cuts.push_back(k);
  }
  cuts.push_back(b);
  typename NurbsCurve<Dim>::Point d[2];
  const auto speed = [&](double u) {
    c.derivatives(u, 1, d);
    return d[1].norm();
  };
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) total += integrate(speed, cuts[i], cuts[i + 1], options);
  return total;
}

template <int Dim>
double arc_length(const NurbsCurve<Dim>& c, const QuadratureOptions& options) {
  return arc_length(c, c.first_param(), c.last_param(), options);
}

template double arc_length(const NurbsCurve<2>&, double, double, const QuadratureOptions&);
template double arc_length(const NurbsCurve<3>&, double, double, const QuadratureOptions&);
template double arc_length(const NurbsCurve<2>&, const QuadratureOptions&);
template double arc_length(const NurbsCurve<3>&, const QuadratureOptions&);

}  // namespace brep::geom
