#pragma once
// The checks on one step of a stress case: its three Booleans (union, intersection,
// difference, in that order) against the engine's own validity check, OCCT's check of the
// result, the closed form where there is one, else OCCT's Boolean on the same inputs, and
// the three together by inclusion-exclusion.

#include <span>

#include "stress/case_report.hpp"

namespace brep::stress {

struct StepScale {
  double first_volume = 0.0;  // the operands' volumes, for inclusion-exclusion
  double second_volume = 0.0;
  // Volumes agree within agreement * max(first_volume, second_volume); against OCCT also
  // within `occt_band`, how far OCCT's volume may be off by its own tolerance (the operands'
  // area times it), which at small sizes is far above the agreement asked for.
  double agreement = 1e-6;
  double occt_band = 0.0;
};

// Degrades `r` by what the step's three reports show; true when the step passed. OCCT's
// volume for one operation is not held against the engine when OCCT contradicts itself
// there: the engine's three volumes satisfy inclusion-exclusion and OCCT's other volumes
// (one or both: OCCT may fail on one) agree with the engine's, so they imply the engine's
// volume for this one too (counted in `r.occt_contradicts_itself`).
bool judge_step(CaseReport& r, std::span<const OpReport> ops, const StepScale& scale);

}  // namespace brep::stress
