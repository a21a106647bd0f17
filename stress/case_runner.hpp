#pragma once
// Runs one stress case in this process: every step's three Booleans by the engine, each
// checked by the engine's own validity check, by OCCT's (the result exported, no free edges
// allowed), against the closed form or else OCCT's Boolean on the same inputs, and the three
// together by inclusion-exclusion. Volumes agree within `agreement` times the larger
// operand's volume; against OCCT, also within OCCT's own tolerance band (the operands' area
// times the tolerance), which decides at millimetre sizes.

#include <cstddef>
#include <string>
#include <vector>

#include "stress/case_report.hpp"
#include "stress/stress_case.hpp"

namespace brep::stress {

struct RunOptions {
  // Volumes agree when they differ by at most this times the larger operand's volume.
  double agreement = 1e-6;
  bool compare_with_occt = true;  // ignored in a build without OCCT
  int threads = 0;                // for the engine's Booleans; 0: all cores
  double time_limit = 60.0;       // seconds per engine Boolean (BooleanOptions::time_limit)
  std::size_t memory_limit = std::size_t{4} << 30;  // heap growth per engine Boolean, bytes; 0: none
  // When set, the operands of the first failing step are written there (a.btx, b.btx and,
  // with OCCT, a.step, b.step).
  std::string failure_dir;
};

CaseReport run_case(const StressCase& c, const RunOptions& options);

// The case's operands as the generator gives them (the first solid, every tool) written to
// `dir`; the names written. For a case that crashed or hung before it could write its own.
std::vector<std::string> write_case_inputs(const StressCase& c, const std::string& dir);

}  // namespace brep::stress
