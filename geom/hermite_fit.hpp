#pragma once
// Plane curves known by their jets (the value and first three derivatives at any parameter)
// as B-splines of degree 7 in the same parameter: Hermite interpolation of the jets at the
// fit's knots, C3 where the curve is, each span that strays cut by its error. The pcurves of
// analytic surfaces carried over to their NURBS forms (coordinate_map.hpp) and conic pcurves
// kept in their own parameter (io_step) are made so.

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::geom {

using Jet2 = std::array<Vec2, 4>;

struct JetCurve {
  std::function<Vec2(double)> value;
  // At a parameter where the curve is less than C3 either side's jet; the fit asks just below
  // such a parameter (std::nextafter) for the left side's.
  std::function<Jet2(double)> jet;
};

// The fit over [a, b]. Spans start at `rough` (sorted parameters inside (a, b) where the curve
// is less than C3: the spans join C2 there, each with its own side's third derivative); each
// span is checked at its quarters and at the parameters of `checks` (sorted) inside it and
// halfway between them, and cut into as many pieces as its error asks for until it stays
// within half the tolerance. A span too short to cut that still strays gets its chord (C0).
// Nothing when `spans` runs out first (or the chord strays too); it is decreased by the spans
// used.
std::optional<NurbsCurve2> hermite_fit(const JetCurve& f, double a, double b, const std::vector<double>& rough,
                                       const std::vector<double>& checks, double tolerance, int& spans);

}  // namespace brep::geom
