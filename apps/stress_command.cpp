// brep stress: random Boolean cases in families that target failure, each run in its own
// process, checked against closed forms, OCCT and inclusion-exclusion.

#include <unistd.h>

#include <iostream>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "stress/stress_run.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep stress [--seed S] [--count N] [--time-limit SEC] [--json] [--families F,...]
                   [--case K] [--out DIR] [--no-files] [--no-occt] [--agreement R] [--threads N]

Generates N Boolean cases from seed S, the families taken in turn, runs union, intersection
and difference on each (a chain of ten for 'repeated'), every case in its own process so that
a crash or a hang is caught, and checks each result: the engine's validity check; OCCT's
BRepCheck_Analyzer on the exported result, with no free edges; the volume against the closed
form where the family has one, else against OCCT's Boolean on the same inputs, within OCCT's
own tolerance band (the operands' area times the tolerance) where that is wider (OCCT can be
wrong too: where it is off a closed form the engine meets, that is counted); and
inclusion-exclusion, vol(A u B) + vol(A n B) = vol(A) + vol(B), vol(A - B) = vol(A) - vol(A n B).
Verdicts: passed, wrong (a check failed), error (the engine refused with a message), crashed,
timed out. Each failing case is written to DIR/seed-S-case-K/ (its operands as .btx and .step,
case.txt with the problems and `brep make` lines) with the command that reproduces it.

families: general, point-contact, curve-tangent, coincident, shared-edge, near-coincident,
          tiny-overlap, nested, pole-seam, extreme, repeated
  --seed S         the run's seed [1]
  --count N        cases 0 .. N-1 [55]
  --case K         only case K of the run (the reproduction of a failure), in detail
  --families F,..  only these families, in turn [all]
  --time-limit SEC per Boolean of the engine, which then gives up with an error [60]; a case's
                   process is killed (timed out) after 6 SEC + 30 s per step (OCCT's Booleans get SEC each too)
  --memory-limit MIB  per Boolean of the engine: the heap may grow by MIB mebibytes before it
                   gives up with an error; 0 for no limit [4096]
  --agreement R    volumes agree within R times the larger operand's volume [1e-6]
  --out DIR        where failing cases are written [stress-failures]
  --no-files       write nothing
  --no-occt        skip OCCT's checks and Booleans (closed forms and inclusion-exclusion only)
  --threads N      threads of each Boolean; 0 for all cores [0]
  --json           {"cases", "passed", "wrong", "errors", "crashed", "timed_out", "families",
                   "verdicts" (one per case), "reported" (the failing cases), ...}
Exit status: 0 when no case is wrong, crashed or timed out (an error is a clear refusal), else 1.
)";

std::vector<stress::Family> parse_families(const std::string& list) {
  std::vector<stress::Family> out;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t end = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, end - at);
    const std::optional<stress::Family> f = stress::family_from_string(name);
    if (!f) throw UsageError(fmt::format("unknown stress family '{}'", name));
    out.push_back(*f);
    at = end + 1;
  }
  return out;
}

void tally_row(std::ostream& out, std::string_view name, const stress::Tally& t) {
  out << fmt::format("  {:<16} {:>6} {:>7} {:>6} {:>7} {:>8} {:>10}\n", name, t.cases, t.passed, t.wrong, t.errors,
                     t.crashed, t.timed_out);
}

void tally_json(JsonWriter& j, const stress::Tally& t) {
  j.key("cases").value(t.cases).key("passed").value(t.passed).key("wrong").value(t.wrong);
  j.key("errors").value(t.errors).key("crashed").value(t.crashed).key("timed_out").value(t.timed_out);
}

std::string optional_number(const std::optional<double>& x) { return x ? fmt::format("{:.12g}", *x) : "-"; }

void print_ops(std::ostream& out, const stress::CaseReport& r) {
  out << fmt::format("    {:>4} {:<12} {:>20} {:>9} {:>20} {:>20} {:>9}  {}\n", "step", "operation", "engine volume", "ms",
                     "closed form", "OCCT volume", "OCCT ms", "valid (engine, OCCT)");
  for (const stress::OpReport& o : r.ops) {
    const std::string valid = !o.completed ? "failed" : fmt::format("{}, {}", o.defects == 0 ? "yes" : "no",
                                                                    o.occt_valid ? (*o.occt_valid ? "yes" : "no") : "-");
    out << fmt::format("    {:>4} {:<12} {:>20} {:>9.1f} {:>20} {:>20} {:>9.1f}  {}\n", o.step + 1,
                       boolean::to_string(o.op), o.completed ? fmt::format("{:.12g}", o.volume) : "-", o.milliseconds,
                       optional_number(o.expected), optional_number(o.occt_volume), o.occt_milliseconds, valid);
  }
}

void print_text(std::ostream& out, const stress::StressOptions& options, const stress::StressSummary& s, bool detail) {
  out << fmt::format("stress run, seed {}: {} cases in {:.1f} s\n", options.seed, s.total.cases, s.seconds);
  out << fmt::format("  {:<16} {:>6} {:>7} {:>6} {:>7} {:>8} {:>10}\n", "family", "cases", "passed", "wrong", "errors",
                     "crashed", "timed out");
  for (int k = 0; k < stress::kFamilyCount; ++k) {
    const stress::Tally& t = s.families[static_cast<std::size_t>(k)];
    if (t.cases > 0) tally_row(out, stress::to_string(static_cast<stress::Family>(k)), t);
  }
  tally_row(out, "all", s.total);
  if (s.occt_off_closed_form > 0) {
    out << fmt::format("OCCT's volume was off the closed form (which the engine met) in {} Booleans\n",
                       s.occt_off_closed_form);
  }
  if (s.occt_contradicts_itself > 0) {
    out << fmt::format("OCCT's volume contradicted its other two (which agreed with the engine's) in {} Booleans\n",
                       s.occt_contradicts_itself);
  }
  for (const stress::CaseOutcome& o : s.reported) {
    out << fmt::format("\ncase {} ({}, {}, {:.1f} s): {}\n", o.c.index, stress::to_string(o.c.family),
                       stress::to_string(o.report.verdict), o.seconds, o.c.what);
    for (const std::string& p : o.report.problems) out << "  " << p << "\n";
    if (detail) print_ops(out, o.report);
    out << "  reproduce: " << o.reproduce << "\n";
    if (!o.report.files.empty()) {
      out << "  files:";
      for (const std::string& f : o.report.files) out << " " << f;
      out << "\n";
    }
  }
}

void print_json(std::ostream& out, const stress::StressOptions& options, const stress::StressSummary& s) {
  JsonWriter j(out);
  j.begin_object().key("seed").value(static_cast<long>(options.seed));
  tally_json(j, s.total);
  j.key("occt_off_closed_form").value(s.occt_off_closed_form);
  j.key("occt_contradicts_itself").value(s.occt_contradicts_itself).key("seconds").value(s.seconds);
  j.key("families").begin_object();
  for (int k = 0; k < stress::kFamilyCount; ++k) {
    const stress::Tally& t = s.families[static_cast<std::size_t>(k)];
    if (t.cases == 0) continue;
    j.key(stress::to_string(static_cast<stress::Family>(k))).begin_object();
    tally_json(j, t);
    j.end_object();
  }
  j.end_object().key("verdicts").begin_array();
  for (const stress::Verdict v : s.verdicts) j.value(stress::to_string(v));
  j.end_array().key("reported").begin_array();
  for (const stress::CaseOutcome& o : s.reported) {
    j.begin_object().key("case").value(o.c.index).key("family").value(stress::to_string(o.c.family));
    j.key("what").value(o.c.what).key("verdict").value(stress::to_string(o.report.verdict));
    j.key("seconds").value(o.seconds).key("reproduce").value(o.reproduce);
    j.key("problems").begin_array();
    for (const std::string& p : o.report.problems) j.value(p);
    j.end_array().key("files").begin_array();
    for (const std::string& f : o.report.files) j.value(f);
    j.end_array().end_object();
  }
  j.end_array().end_object();
  out << "\n";
}

void progress_bar(int done, int total, const stress::StressSummary& s) {
  const int width = 30, filled = total > 0 ? done * width / total : width;
  std::cerr << fmt::format("\r  [{}{}] {}/{}  passed {}  wrong {}  errors {}  crashed {}  timed out {}",
                           std::string(static_cast<std::size_t>(filled), '='),
                           std::string(static_cast<std::size_t>(width - filled), ' '), done, total, s.total.passed,
                           s.total.wrong, s.total.errors, s.total.crashed, s.total.timed_out);
  if (done == total) std::cerr << "\n";
  std::cerr.flush();
}

}  // namespace

int stress_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"--seed", "--count", "--case", "--families", "--time-limit", "--memory-limit", "--agreement", "--out", "--threads"},
                    {"--help", "--json", "--no-files", "--no-occt"});
  if (a.flag("--help")) {
    out << kHelp;
    return kExitOk;
  }
  a.require_positional(0, "nothing");
  stress::StressOptions options;
  const long seed = a.integer("--seed", 1), count = a.integer("--count", options.count);
  if (seed < 0) throw UsageError("option '--seed' must not be negative");
  if (count < 0) throw UsageError("option '--count' must not be negative");
  options.seed = static_cast<std::uint64_t>(seed);
  options.count = static_cast<int>(count);
  if (a.has("--case")) {
    const long k = a.integer("--case", 0);
    if (k < 0) throw UsageError("option '--case' must not be negative");
    options.only_case = static_cast<int>(k);
  }
  if (const auto f = a.value("--families")) options.families = parse_families(*f);
  options.run.time_limit = a.number("--time-limit", options.run.time_limit);
  if (!(options.run.time_limit > 0)) throw UsageError("option '--time-limit' must be positive");
  options.run.memory_limit = a.mebibytes("--memory-limit", options.run.memory_limit);
  options.run.agreement = a.number("--agreement", options.run.agreement);
  if (!(options.run.agreement > 0)) throw UsageError("option '--agreement' must be positive");
  const long threads = a.integer("--threads", 0);
  if (threads < 0) throw UsageError("option '--threads' must not be negative");
  options.run.threads = static_cast<int>(threads);
  options.run.compare_with_occt = !a.flag("--no-occt");
  options.failure_dir = a.flag("--no-files") ? std::string() : a.value("--out").value_or(options.failure_dir);
  const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) != 0;
  const stress::StressSummary summary =
      stress::run_stress(options, terminal ? progress_bar : std::function<void(int, int, const stress::StressSummary&)>());
  if (a.flag("--json")) {
    print_json(out, options, summary);
  } else {
    print_text(out, options, summary, options.only_case.has_value());
  }
  const stress::Tally& t = summary.total;
  return t.wrong + t.crashed + t.timed_out == 0 ? kExitOk : kExitFailure;
}

}  // namespace brep::cli
