#include "stress/step_judgement.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace brep::stress {

namespace {

bool all_completed(std::span<const OpReport> ops) {
  return std::all_of(ops.begin(), ops.end(), [](const OpReport& o) { return o.completed; });
}

// |union + intersection - (va + vb)| and |difference + intersection - va|, the larger.
double inclusion_exclusion_error(double u, double i, double d, double va, double vb) {
  return std::max(std::abs(u + i - va - vb), std::abs(d + i - va));
}

bool agrees_with_occt(const OpReport& o, double slack) {
  return o.completed && o.occt_volume && std::abs(o.volume - *o.occt_volume) <= slack;
}

// The engine's three volumes are consistent and OCCT's other volumes that exist (one at
// least; OCCT may have failed on the third) agree with the engine's: any one of them implies
// the engine's volume for operation `j` by inclusion-exclusion, whatever OCCT's own says.
bool occt_implies_engine(std::span<const OpReport> ops, std::size_t j, const StepScale& s, double slack,
                         double occt_slack) {
  if (!all_completed(ops)) return false;
  if (inclusion_exclusion_error(ops[0].volume, ops[1].volume, ops[2].volume, s.first_volume, s.second_volume) > slack) {
    return false;
  }
  int agreeing = 0;
  for (std::size_t k = 0; k < ops.size(); ++k) {
    if (k == j || !ops[k].occt_volume) continue;
    if (!agrees_with_occt(ops[k], occt_slack)) return false;
    ++agreeing;
  }
  return agreeing > 0;
}

}  // namespace

bool judge_step(CaseReport& r, std::span<const OpReport> ops, const StepScale& s) {
  const Verdict before = r.verdict;
  const std::size_t problems = r.problems.size();
  const double slack = s.agreement * std::max(s.first_volume, s.second_volume);
  const double occt_slack = std::max(slack, s.occt_band);
  for (std::size_t j = 0; j < ops.size(); ++j) {
    const OpReport& o = ops[j];
    const std::string where = fmt::format("step {} {}", o.step + 1, boolean::to_string(o.op));
    if (!o.completed) {
      degrade(r, Verdict::kError, fmt::format("{}: the engine failed: {}", where, o.error));
      continue;
    }
    if (o.defects > 0) degrade(r, Verdict::kWrong, fmt::format("{}: {} validity defects: {}", where, o.defects, o.error));
    if (o.occt_valid && !*o.occt_valid) degrade(r, Verdict::kWrong, fmt::format("{}: {}", where, o.occt_error));
    if (o.expected) {
      if (std::abs(o.volume - *o.expected) > slack) {
        degrade(r, Verdict::kWrong, fmt::format("{}: volume {:.12g}, closed form {:.12g}", where, o.volume, *o.expected));
      } else if (o.occt_volume && std::abs(*o.occt_volume - *o.expected) > slack) {
        ++r.occt_off_closed_form;
      }
    } else if (o.occt_volume && !agrees_with_occt(o, occt_slack)) {
      if (ops.size() == 3 && occt_implies_engine(ops, j, s, slack, occt_slack)) {
        ++r.occt_contradicts_itself;
      } else {
        degrade(r, Verdict::kWrong, fmt::format("{}: volume {:.12g}, OCCT's {:.12g}", where, o.volume, *o.occt_volume));
      }
    }
  }
  if (ops.size() == 3 && all_completed(ops)) {
    const double u = ops[0].volume, i = ops[1].volume, d = ops[2].volume;
    if (inclusion_exclusion_error(u, i, d, s.first_volume, s.second_volume) > slack) {
      degrade(r, Verdict::kWrong,
              fmt::format("step {}: inclusion-exclusion fails: union {:.12g} + intersection {:.12g} against "
                          "{:.12g} + {:.12g}, difference {:.12g}",
                          ops[0].step + 1, u, i, s.first_volume, s.second_volume, d));
    }
  }
  return r.verdict == before && r.problems.size() == problems;
}

}  // namespace brep::stress
