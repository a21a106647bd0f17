#include "stress/stress_run.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "base/error.hpp"
#include "stress/isolated_run.hpp"

namespace brep::stress {

void Tally::add(Verdict v) {
  ++cases;
  switch (v) {
    case Verdict::kPassed: ++passed; break;
    case Verdict::kWrong: ++wrong; break;
    case Verdict::kError: ++errors; break;
    case Verdict::kCrashed: ++crashed; break;
    case Verdict::kTimedOut: ++timed_out; break;
  }
}

std::string reproduce_command(const StressOptions& options, int index) {
  std::string families;
  for (const Family f : options.families) {
    if (!families.empty()) families += ',';
    families += to_string(f);
  }
  return fmt::format("brep stress --seed {} --case {}{}", options.seed, index,
                     families.empty() ? "" : " --families " + families);
}

namespace {

CaseOutcome run_one(const StressOptions& options, int index) {
  CaseOutcome out;
  out.c = generate_case(options.seed, index, options.families);
  out.reproduce = reproduce_command(options, index);
  const std::string dir = options.failure_dir.empty()
                              ? std::string()
                              : (std::filesystem::path(options.failure_dir) /
                                 fmt::format("seed-{}-case-{}", options.seed, index))
                                    .string();
  RunOptions run = options.run;
  run.failure_dir = dir;
  const auto start = std::chrono::steady_clock::now();
  const double limit =
      (6.0 * options.run.time_limit + 30.0) * static_cast<double>(std::max<std::size_t>(1, out.c.steps.size()));
  const IsolatedResult isolated = run_isolated([&] { return encode(run_case(out.c, run)); }, limit);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (isolated.end == IsolatedResult::End::kFinished) {
    try {
      out.report = decode(isolated.output);
    } catch (const Error& e) {
      degrade(out.report, Verdict::kCrashed, fmt::format("the case's report is unreadable: {}", e.what()));
    }
  } else {
    degrade(out.report, isolated.end == IsolatedResult::End::kTimedOut ? Verdict::kTimedOut : Verdict::kCrashed,
            isolated.detail);
    if (!dir.empty()) {
      // The inputs as generated, written by a process of their own (this one stays thread-free).
      const IsolatedResult written = run_isolated(
          [&] {
            std::string names;
            for (const std::string& f : write_case_inputs(out.c, dir)) names += f + "\n";
            return names;
          },
          60.0);
      for (std::size_t at = 0; at < written.output.size();) {
        const std::size_t end = written.output.find('\n', at);
        out.report.files.push_back(written.output.substr(at, end - at));
        at = end == std::string::npos ? written.output.size() : end + 1;
      }
    }
  }
  if (out.report.verdict != Verdict::kPassed && !dir.empty()) {
    std::FILE* f = std::fopen((std::filesystem::path(dir) / "case.txt").c_str(), "w");
    if (f != nullptr) {
      std::fprintf(f, "%s\n%s: %s\nreproduce: %s\n", std::string(to_string(out.c.family)).c_str(),
                   std::string(to_string(out.report.verdict)).c_str(), out.c.what.c_str(), out.reproduce.c_str());
      std::fprintf(f, "first: brep make %s -o a.step\n", make_arguments(out.c.first).c_str());
      for (std::size_t k = 0; k < out.c.steps.size(); ++k) {
        std::fprintf(f, "step %zu (%s carried): brep make %s -o b.step\n", k + 1,
                     std::string(boolean::to_string(out.c.steps[k].carry)).c_str(),
                     make_arguments(out.c.steps[k].tool).c_str());
      }
      for (const std::string& p : out.report.problems) std::fprintf(f, "problem: %s\n", p.c_str());
      std::fclose(f);
    }
  }
  return out;
}

}  // namespace

StressSummary run_stress(const StressOptions& options,
                         const std::function<void(int done, int total, const StressSummary&)>& progress) {
  if (options.count < 0) throw Error(ErrorCode::kInvalidArgument, "the number of stress cases must not be negative");
  if (!(options.run.time_limit > 0)) throw Error(ErrorCode::kInvalidArgument, "the time limit must be positive");
  std::vector<int> indices;
  if (options.only_case) {
    indices.push_back(*options.only_case);
  } else {
    for (int i = 0; i < options.count; ++i) indices.push_back(i);
  }
  StressSummary summary;
  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  for (const int index : indices) {
    CaseOutcome outcome = run_one(options, index);
    summary.total.add(outcome.report.verdict);
    summary.verdicts.push_back(outcome.report.verdict);
    summary.families[static_cast<std::size_t>(outcome.c.family)].add(outcome.report.verdict);
    summary.occt_off_closed_form += outcome.report.occt_off_closed_form;
    summary.occt_contradicts_itself += outcome.report.occt_contradicts_itself;
    if (outcome.report.verdict != Verdict::kPassed || options.only_case) summary.reported.push_back(std::move(outcome));
    ++done;
    if (progress) progress(done, static_cast<int>(indices.size()), summary);
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace brep::stress
