#pragma once
// What running one stress case found: per Boolean, the engine's outcome, the checks on it and
// the references it was held to; for the case, a verdict and the reasons for it. Reports
// cross from the process that ran the case to the one that tallies them as text (encode,
// decode), so that a case that crashes takes only its own process down.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "boolean/boolean.hpp"

namespace brep::stress {

// Worst first: a case gets the worst verdict of its checks.
enum class Verdict { kCrashed, kTimedOut, kWrong, kError, kPassed };
std::string_view to_string(Verdict v);

struct OpReport {
  int step = 0;
  boolean::Operation op = boolean::Operation::kUnion;
  bool completed = false;  // the engine returned a result; else `error` says what it threw
  std::string error;
  double volume = 0.0;
  int solids = 0;
  double milliseconds = 0.0;
  std::optional<double> expected;  // by closed form
  int defects = 0;                 // the engine's own validity check of the result
  std::optional<bool> occt_valid;  // BRepCheck_Analyzer with no free edges, on the engine's result
  std::optional<double> occt_volume;  // OCCT's Boolean on the same inputs; else `occt_error`
  std::string occt_error;
  double occt_milliseconds = 0.0;
};

struct CaseReport {
  Verdict verdict = Verdict::kPassed;
  std::vector<std::string> problems;  // one line each: what is wrong or failed, and where
  std::vector<OpReport> ops;
  // OCCT's volume is off a closed form that the engine meets (OCCT was the one wrong).
  int occt_off_closed_form = 0;
  // OCCT's volume for an operation contradicts its other two, which agree with the engine's
  // (see judge_step): OCCT was the one wrong.
  int occt_contradicts_itself = 0;
  std::vector<std::string> files;  // the failing step's operands, as written
};

// The verdict made worse by `v` with the reason `why`.
void degrade(CaseReport& report, Verdict v, std::string why);

std::string encode(const CaseReport& report);
// Throws brep::Error when the text is not an encoded report.
CaseReport decode(std::string_view text);

}  // namespace brep::stress
