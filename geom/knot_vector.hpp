#pragma once
// Knot vectors of B-splines: validation, span search, basis functions and their derivatives.
// A knot vector of degree p for n control points has n + p + 1 knots; the parametric domain
// is [knots[p], knots[n]].

#include <span>
#include <string_view>
#include <vector>

namespace brep::geom {

// OCCT's limit too; keeps the evaluators' scratch arrays on the stack.
inline constexpr int kMaxDegree = 25;

// Throws brep::Error(kInvalidKnots) naming `what` and the rule that failed: degree in
// [1, kMaxDegree], n + p + 1 knots, finite, non-decreasing, every multiplicity <= p + 1,
// a non-empty domain; with `require_clamped`, the first and last p + 1 knots equal.
void validate_knots(std::span<const double> knots, int degree, std::size_t control_points,
                    bool require_clamped, std::string_view what);

// Index k of the knot span [knots[k], knots[k+1]) holding u, in [p, n - 1]; u outside the
// domain is clamped to it, and u at the domain's end falls into the last non-empty span.
int find_span(std::span<const double> knots, int degree, double u);

// The p + 1 non-zero basis functions N_{k-p..k, p}(u) of span k, written to `out`.
void basis_functions(std::span<const double> knots, int span, int degree, double u, double* out);

// Basis functions and their derivatives up to `order`: out[r * (p + 1) + j] is the r-th
// derivative of N_{k-p+j, p}(u). Derivatives above the degree are zero.
void basis_derivatives(std::span<const double> knots, int span, int degree, double u, int order,
                       double* out);

// How many times `u` appears in the knot vector (exact comparison: knots are data, and
// nearly equal knots are distinct knots).
int multiplicity(std::span<const double> knots, double u);

// The distinct knot values inside the open domain (knots[p], knots[n]).
std::vector<double> interior_breaks(std::span<const double> knots, int degree);

bool is_clamped(std::span<const double> knots, int degree);

}  // namespace brep::geom
