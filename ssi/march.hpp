#pragma once
// Tracing one branch from a start point: predictor along the tangent na x nb, corrector onto
// both surfaces in the plane normal to the tangent at the predicted point, steps bounded by
// the sagitta, the turn of the tangent, the fitting error of a cubic and the distance to a
// place where the normals become parallel. Stops at a domain boundary (solved onto it), when
// the branch closes on its start, or at a contact (normals parallel).

#include <vector>

#include "ssi/surface_pair.hpp"

namespace brep::ssi {

struct Trace {
  std::vector<State> states;
  std::vector<double> curvature;  // of the intersection curve at each state
  bool closed = false;
  EndKind start = EndKind::kBoundary, end = EndKind::kBoundary;
};

// Nothing (an empty trace) when the seed itself is a contact. Throws brep::Error naming the
// place when the step halvings or the point budget run out.
Trace trace_branch(const SurfacePair& surfaces, const State& seed);

// The curvature of the intersection curve at f along t (the curve's unit tangent).
double intersection_curvature(const PairFrame& f, const Vec3& t);

}  // namespace brep::ssi
