#include "geom/degree_elevation.hpp"

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/collocation.hpp"
#include "geom/detail/spline_views.hpp"

namespace brep::geom {

namespace {

// The homogeneous form is a piecewise polynomial, so it lies exactly in the spline space of
// degree p + t whose knots are those of the input with every distinct value repeated t more
// times; collocation at that space's Greville abscissae recovers it. Pieces separated by a
// knot of full multiplicity (a discontinuity) are elevated one by one: collocation across a
// discontinuity is singular.
template <class P>
detail::Spline<P> elevate_continuous(const detail::Spline<P>& s, int times) {
  const int q = s.degree + times;
  std::vector<double> knots;
  for (std::size_t i = 0; i < s.knots.size();) {
    std::size_t j = i;
    while (j < s.knots.size() && s.knots[j] == s.knots[i]) ++j;
    knots.insert(knots.end(), j - i + static_cast<std::size_t>(times), s.knots[i]);
    i = j;
  }
  const std::vector<double> g = detail::greville_abscissae(q, knots);
  Eigen::MatrixXd values(static_cast<Eigen::Index>(g.size()), s.points[0].size());
  for (std::size_t i = 0; i < g.size(); ++i) values.row(static_cast<Eigen::Index>(i)) = detail::evaluate(s, g[i]).transpose();
  std::vector<P> points = detail::from_rows<P>(detail::solve_collocation(q, knots, g, values));
  return {q, std::move(knots), std::move(points)};
}

template <class P>
detail::Spline<P> elevate(detail::Spline<P> s, int times, const char* what) {
  if (times < 0 || s.degree + times > kMaxDegree) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: cannot raise degree {} by {} (at most {})", what, s.degree, times, kMaxDegree));
  }
  if (times == 0) return s;
  // Cut at interior knots of multiplicity p + 1.
  std::vector<detail::Spline<P>> pieces;
  for (double b : interior_breaks(s.knots, s.degree)) {
    if (multiplicity(s.knots, b) == s.degree + 1) {
      auto [left, right] = detail::split(std::move(s), b);
      pieces.push_back(std::move(left));
      s = std::move(right);
    }
  }
  pieces.push_back(std::move(s));
  detail::Spline<P> out = elevate_continuous(pieces[0], times);
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    detail::Spline<P> next = elevate_continuous(pieces[k], times);
    // Join: both sides clamp the shared knot q + 1 times; the join keeps q + 1 copies.
    out.knots.insert(out.knots.end(), next.knots.begin() + (next.degree + 1), next.knots.end());
    out.points.insert(out.points.end(), next.points.begin(), next.points.end());
  }
  return out;
}

}  // namespace

template <int Dim>
NurbsCurve<Dim> elevate_degree(const NurbsCurve<Dim>& c, int times) {
  return detail::as_curve<Dim>(elevate(detail::as_spline(c), times, "elevate_degree"));
}

NurbsSurface elevate_degree(const NurbsSurface& s, Direction d, int times) {
  return detail::as_surface(s, d, elevate(detail::as_spline(s, d), times, "elevate_degree (surface)"));
}

template NurbsCurve<2> elevate_degree(const NurbsCurve<2>&, int);
template NurbsCurve<3> elevate_degree(const NurbsCurve<3>&, int);

}  // namespace brep::geom
