#include "stress/case_runner.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/text_format.hpp"
#include "brep/validity.hpp"
#include "pmc/shell_placement.hpp"
#include "stress/step_judgement.hpp"
#include "stress/isolated_run.hpp"
#if BREP_WITH_OCCT
#include <tbb/global_control.h>

#include "io_step/export.hpp"
#include "io_step/oracle.hpp"
#endif

namespace brep::stress {

namespace {

using boolean::Operation;
// OCCT's Booleans get the engine's time limit each too (they stop at their next progress
// check once it has passed).
constexpr double kOcctTimeFactor = 1.0;
// Its process is killed after this many times its limit (OCCT's deadline is only checked at
// its progress points).
constexpr double kOcctKillFactor = 1.5;

constexpr std::array<Operation, 3> kOperations{Operation::kUnion, Operation::kIntersection, Operation::kDifference};

double volume(const Model& m) {
  double v = 0.0;
  for (const Solid& s : m.solids) v += mass_properties(s).volume;
  return v;
}

Model single(const Solid& s) {
  Model m;
  m.solids.push_back(s);
  return m;
}

std::vector<std::string> write_operands(const std::string& dir, const std::vector<std::pair<std::string, Solid>>& solids) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  for (const auto& [name, solid] : solids) {
    const std::string base = (std::filesystem::path(dir) / name).string();
    save_text(base + ".btx", single(solid));
    written.push_back(base + ".btx");
#if BREP_WITH_OCCT
    io::export_model(base + ".step", single(solid));
    written.push_back(base + ".step");
#endif
  }
  return written;
}

struct Engine {
  Model result;
  OpReport report;
};

// The engine's Boolean with its own checks and OCCT's view of the result.
Engine run_engine(Operation op, const Solid& a, const Solid& b, double tol, const RunOptions& options) {
  Engine e;
  e.report.op = op;
  boolean::BooleanOptions bo;
  bo.tolerance = tol;
  bo.threads = options.threads;
  bo.time_limit = options.time_limit;
  bo.memory_limit = options.memory_limit;
  const auto start = std::chrono::steady_clock::now();
  try {
    e.result = boolean::combine(op, a, b, bo);
    e.report.completed = true;
  } catch (const Error& err) {
    e.report.error = err.what();
  } catch (const std::exception& err) {
    e.report.error = fmt::format("internal: {}", err.what());
  }
  e.report.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!e.report.completed) return e;
  e.report.volume = volume(e.result);
  e.report.solids = static_cast<int>(e.result.solids.size());
  for (const Solid& s : e.result.solids) {
    const std::vector<Defect> defects = pmc::solid_defects(s, Tolerance{e.result.tolerance});
    e.report.defects += static_cast<int>(defects.size());
    if (!defects.empty() && e.report.error.empty()) e.report.error = defects.front().message;
  }
#if BREP_WITH_OCCT
  if (options.compare_with_occt && !e.result.solids.empty()) {
    try {
      const io::OracleCheck view = io::oracle_check(e.result);
      e.report.occt_valid = view.valid && view.free_edges == 0;
      if (!*e.report.occt_valid) {
        e.report.occt_error = fmt::format("OCCT: {} free edges{}{}", view.free_edges, view.problems.empty() ? "" : "; ",
                                          view.problems.empty() ? "" : view.problems.front());
      }
    } catch (const Error& err) {
      e.report.occt_valid = false;
      e.report.occt_error = fmt::format("OCCT cannot take the result: {}", err.what());
    }
  }
#endif
  return e;
}

// OCCT's Boolean in a process of its own: it does not check its progress everywhere (spheres
// overlapping by 1.3e-6: their intersection ran 106 s past a 10 s limit), and a hang of OCCT's
// must not pass for the engine's. Failing, crashing or killed, it is recorded, not held
// against the engine.
void run_occt(OpReport& o, const Solid& a, const Solid& b, double tol, const RunOptions& options) {
#if BREP_WITH_OCCT
  if (!options.compare_with_occt) return;
  const auto start = std::chrono::steady_clock::now();
  const double limit = kOcctTimeFactor * options.time_limit;
  const io::OracleOperation op = static_cast<io::OracleOperation>(static_cast<int>(o.op));
  const IsolatedResult r = run_isolated(
      [&]() -> std::string {
        // The forked child has no TBB workers: the conversion of OCCT's result runs on this thread.
        const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        try {
          return fmt::format("volume {:.17g}", volume(io::oracle_boolean(op, a, b, tol, limit)));
        } catch (const std::exception& err) {
          return fmt::format("error {}", err.what());
        }
      },
      kOcctKillFactor * limit);
  std::string why;
  if (r.end == IsolatedResult::End::kTimedOut) {
    why = fmt::format("OCCT's Boolean was still running after {:g} s (stopped)", kOcctKillFactor * limit);
  } else if (r.end == IsolatedResult::End::kCrashed) {
    why = fmt::format("OCCT's Boolean crashed: {}", r.detail);
  } else if (r.output.rfind("volume ", 0) == 0) {
    o.occt_volume = std::stod(r.output.substr(7));
  } else {
    why = fmt::format("OCCT's Boolean failed: {}", r.output.rfind("error ", 0) == 0 ? r.output.substr(6) : r.output);
  }
  if (!why.empty() && o.occt_error.empty()) o.occt_error = why;
  o.occt_milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
#else
  (void)o, (void)a, (void)b, (void)tol, (void)options;
#endif
}

}  // namespace

CaseReport run_case(const StressCase& c, const RunOptions& options) {
  CaseReport r;
  const Tolerance tol{c.tolerance};
  Solid running;
  try {
    running = make_solid(c.first, tol);
  } catch (const Error& e) {
    degrade(r, Verdict::kError, fmt::format("the first operand cannot be built: {}", e.what()));
    return r;
  }
  std::optional<double> running_volume = closed_volume(c.first);
  for (std::size_t k = 0; k < c.steps.size(); ++k) {
    const Step& step = c.steps[k];
    Solid tool;
    try {
      tool = make_solid(step.tool, tol);
    } catch (const Error& e) {
      degrade(r, Verdict::kError, fmt::format("step {}: the tool cannot be built: {}", k + 1, e.what()));
      return r;
    }
    const double va = step.running_volume.value_or(running_volume ? *running_volume : mass_properties(running).volume);
    const double vb = closed_volume(step.tool).value_or(mass_properties(tool).volume);
    std::array<Engine, 3> results;
    for (std::size_t j = 0; j < kOperations.size(); ++j) {
      results[j] = run_engine(kOperations[j], running, tool, c.tolerance, options);
      OpReport& o = results[j].report;
      o.step = static_cast<int>(k);
      if (step.intersection) {
        const double i = *step.intersection;
        o.expected = j == 0 ? va + vb - i : j == 1 ? i : va - i;
      }
      run_occt(o, running, tool, c.tolerance, options);
      r.ops.push_back(o);
    }
    const double band = c.tolerance * (mass_properties(running).area + mass_properties(tool).area);
    const bool passed = judge_step(r, std::span<const OpReport>(r.ops).last(3),
                                   {.first_volume = va, .second_volume = vb, .agreement = options.agreement, .occt_band = band});
    if (!passed && !options.failure_dir.empty() && r.files.empty()) {
      try {
        r.files = write_operands(options.failure_dir, {{"a", running}, {"b", tool}});
      } catch (const std::exception& e) {
        r.problems.push_back(fmt::format("the operands could not be written: {}", e.what()));
      }
    }
    const Engine& carried = results[static_cast<std::size_t>(step.carry)];
    if (k + 1 == c.steps.size() || !carried.report.completed) break;
    if (carried.result.solids.empty()) {
      running = tool;  // an empty result: the chain goes on from the tool
      running_volume = vb;
    } else {
      try {
        running = boolean::as_one_solid(carried.result, {.tolerance = carried.result.tolerance});
      } catch (const Error& e) {
        degrade(r, Verdict::kError, fmt::format("step {}: the result's solids cannot be joined: {}", k + 1, e.what()));
        break;
      }
      running_volume = carried.report.volume;
    }
  }
  return r;
}

std::vector<std::string> write_case_inputs(const StressCase& c, const std::string& dir) {
  const Tolerance tol{c.tolerance};
  std::vector<std::pair<std::string, Solid>> solids{{"a", make_solid(c.first, tol)}};
  for (std::size_t k = 0; k < c.steps.size(); ++k) {
    solids.emplace_back(c.steps.size() == 1 ? std::string("b") : fmt::format("b{:02}", k + 1), make_solid(c.steps[k].tool, tol));
  }
  return write_operands(dir, solids);
}

}  // namespace brep::stress
