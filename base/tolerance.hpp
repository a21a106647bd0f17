#pragma once
// Tolerances are values handed down by the caller, never globals: a model carries one
// Tolerance and every algorithm that compares lengths, parameters or angles takes it.

namespace brep {

struct Tolerance {
  // Distances in model units below which two points are the same point (OCCT's default too).
  double linear = 1e-7;
  // Parameter differences below which two parameters are the same; algorithms that know a
  // derivative bound derive a tighter one from `linear`.
  double parametric = 1e-9;
  // Angles in radians below which two directions are parallel.
  double angular = 1e-9;
};

}  // namespace brep
