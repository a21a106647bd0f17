#pragma once
// Random NURBS entities for tests: degrees, knot multiplicities and weights drawn so that the
// tests reach rational, non-uniform, multiple-knot cases, reproducibly from a seed.

#include <random>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::test {

using Rng = std::mt19937_64;

// A clamped knot vector on [a, b] for `count` control points of `degree`, interior knots at
// random places with multiplicities 1..max_multiplicity (capped at the degree).
std::vector<double> random_knots(Rng& rng, int degree, int count, int max_multiplicity, double a = 0.0,
                                 double b = 1.0);

// Control points in [-1, 1]^Dim; weights in [0.3, 3] when rational, else 1.
template <int Dim>
geom::NurbsCurve<Dim> random_curve(Rng& rng, int degree, int count, bool rational, int max_multiplicity = 3);

geom::NurbsSurface random_surface(Rng& rng, int degree_u, int degree_v, int count_u, int count_v, bool rational,
                                  int max_multiplicity = 2);

}  // namespace brep::test
