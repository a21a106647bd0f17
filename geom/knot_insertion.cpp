#include "geom/knot_insertion.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "base/error.hpp"
#include "geom/detail/spline_views.hpp"

namespace brep::geom {

namespace {

template <class P>
void checked_insert(detail::Spline<P>& s, double u, int times, const char* what) {
  if (!(u >= s.first() && u <= s.last())) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: knot {} lies outside the domain [{}, {}]", what, u, s.first(), s.last()));
  }
  if (times < 0) throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: negative insertion count {}", what, times));
  const int mult = multiplicity(s.knots, u);
  const bool at_end = u == s.first() || u == s.last();
  if (at_end || mult + times > s.degree) {
    if (times == 0) return;
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{}: inserting {} {} time(s) would make its multiplicity {} exceed the degree {}{}", what,
                            u, times, mult + times, s.degree, at_end ? " (it is a clamped end)" : ""));
  }
  detail::insert_knot(s, u, times);
}

template <class P>
void checked_refine(detail::Spline<P>& s, std::span<const double> knots, const char* what) {
  std::vector<double> sorted(knots.begin(), knots.end());
  std::sort(sorted.begin(), sorted.end());
  for (double u : sorted) checked_insert(s, u, 1, what);
}

}  // namespace

template <int Dim>
NurbsCurve<Dim> insert_knot(const NurbsCurve<Dim>& c, double u, int times) {
  auto s = detail::as_spline(c);
  checked_insert(s, u, times, "insert_knot");
  return detail::as_curve<Dim>(std::move(s));
}

template <int Dim>
NurbsCurve<Dim> refine_knots(const NurbsCurve<Dim>& c, std::span<const double> knots) {
  auto s = detail::as_spline(c);
  checked_refine(s, knots, "refine_knots");
  return detail::as_curve<Dim>(std::move(s));
}

NurbsSurface insert_knot(const NurbsSurface& surface, Direction d, double t, int times) {
  auto s = detail::as_spline(surface, d);
  checked_insert(s, t, times, "insert_knot (surface)");
  return detail::as_surface(surface, d, std::move(s));
}

NurbsSurface refine_knots(const NurbsSurface& surface, Direction d, std::span<const double> knots) {
  auto s = detail::as_spline(surface, d);
  checked_refine(s, knots, "refine_knots (surface)");
  return detail::as_surface(surface, d, std::move(s));
}

template NurbsCurve<2> insert_knot(const NurbsCurve<2>&, double, int);
template NurbsCurve<3> insert_knot(const NurbsCurve<3>&, double, int);
template NurbsCurve<2> refine_knots(const NurbsCurve<2>&, std::span<const double>);
template NurbsCurve<3> refine_knots(const NurbsCurve<3>&, std::span<const double>);

}  // namespace brep::geom
