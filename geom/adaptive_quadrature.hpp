#pragma once
// Adaptive Gauss-Legendre quadrature of smooth functions: the one integrator behind arc
// lengths, loop areas and mass properties.

#include <functional>

namespace brep::geom {

struct QuadratureOptions {
  double relative_tolerance = 1e-14;  // of the integral of |f| (the first estimate of it)
  double absolute_tolerance = 0.0;
  int max_depth = 30;          // nested bisections (bounds the work near kinks)
  int max_bisections = 1000;   // bisections of one call in all (nested calls multiply)
};

// The integral of f over [a, b]: the 21-point Gauss-Kronrod rule on each interval, bisected
// until its error estimate (against the embedded 10-point Gauss rule, as QUADPACK judges it)
// is within tolerance. Exact for polynomials of degree 31; accepted without bisection for
// degree 19 and for smooth functions.
double integrate(const std::function<double(double)>& f, double a, double b, const QuadratureOptions& options = {});

// The same for a function with several components computed together (out has `count` slots);
// the error test uses the largest component.
void integrate(const std::function<void(double, double*)>& f, int count, double a, double b, double* out,
               const QuadratureOptions& options = {});

}  // namespace brep::geom
