#pragma once
// A stress run: cases generated from a seed, each run in its own process under a time limit,
// tallied per family; failing cases written down with their operands and a command that
// reproduces them.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stress/case_report.hpp"
#include "stress/case_runner.hpp"
#include "stress/stress_case.hpp"

namespace brep::stress {

struct StressOptions {
  std::uint64_t seed = 1;
  int count = 55;                 // cases 0 .. count - 1, families in turn
  std::optional<int> only_case;   // just this one (the reproduction of a failure)
  std::vector<Family> families;   // empty: all
  // The run's time_limit bounds each engine Boolean (it gives up with an error); a case's
  // process is killed after (6 time_limit + 30 s) per step: three engine Booleans, three of
  // OCCT's (each in a process of its own, killed after 1.5 time_limit), and a margin.
  RunOptions run;                 // its failure_dir is set per case under `failure_dir`
  std::string failure_dir = "stress-failures";  // empty: write nothing
};

struct Tally {
  int cases = 0, passed = 0, wrong = 0, errors = 0, crashed = 0, timed_out = 0;
  void add(Verdict v);
};

struct CaseOutcome {
  StressCase c;
  CaseReport report;
  double seconds = 0.0;
  std::string reproduce;  // the command line that runs the case again
};

struct StressSummary {
  Tally total;
  std::array<Tally, kFamilyCount> families{};
  std::vector<Verdict> verdicts;      // of every case run, in order
  std::vector<CaseOutcome> reported;  // in full: every case that did not pass, or the one asked for
  int occt_off_closed_form = 0;       // Booleans where OCCT was off a closed form the engine met
  int occt_contradicts_itself = 0;    // Booleans where OCCT's volume contradicted its other two
  double seconds = 0.0;
};

// Runs the cases; `progress` (when set) is called after each with the number done.
StressSummary run_stress(const StressOptions& options,
                         const std::function<void(int done, int total, const StressSummary&)>& progress = {});

// The command line that reruns case `index` of a run with these options.
std::string reproduce_command(const StressOptions& options, int index);

}  // namespace brep::stress
