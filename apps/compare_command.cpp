// brep compare OP A B: the engine's Boolean and OCCT's on the same inputs, side by side.

#include <chrono>
#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/model_files.hpp"
#include "apps/model_summary.hpp"
#include "base/error.hpp"
#include "boolean/boolean.hpp"
#if BREP_WITH_OCCT
#include "io_step/oracle.hpp"
#endif

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep compare union|intersection|difference A B [--json] [--fuzzy T]

Runs the Boolean of A and B (formats: {}; each model's solids united first) with the engine and
with OpenCASCADE (BRepAlgoAPI on the same solids converted exactly), and prints for both the
volume, the time and whether the result is valid (the engine's by its own check and, exported,
by OCCT's BRepCheck_Analyzer with no free edges), and OCCT's time over the engine's.
  --fuzzy T  the tolerance of both operations when it exceeds the models' own (see brep boolean)
  --json   {{"op", "engine": {{...}}, "occt": {{...}}, "volume_difference", "speedup"}}
)";

template <class F>
double milliseconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int compare_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"--fuzzy"}, {"--help", "--json"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
#if BREP_WITH_OCCT
  a.require_positional(3, "OP, A and B");
  const std::string& name = a.positional()[0];
  boolean::Operation op;
  io::OracleOperation occt_op;
  if (name == "union") {
    op = boolean::Operation::kUnion;
    occt_op = io::OracleOperation::kUnion;
  } else if (name == "intersection") {
    op = boolean::Operation::kIntersection;
    occt_op = io::OracleOperation::kIntersection;
  } else if (name == "difference") {
    op = boolean::Operation::kDifference;
    occt_op = io::OracleOperation::kDifference;
  } else {
    throw UsageError(fmt::format("the operation must be union, intersection or difference, not '{}'", name));
  }
  const Model ma = load_model(a.positional()[1], Tolerance{}.linear, false, &err);
  const Model mb = load_model(a.positional()[2], Tolerance{}.linear, false, &err);
  boolean::BooleanOptions options;
  options.tolerance = std::max({ma.tolerance, mb.tolerance, fuzzy_tolerance(a)});
  Model ours, theirs;
  const double ours_ms = milliseconds([&] { ours = boolean::combine(op, ma, mb, options); });
  // OCCT on the same solids: the engine's united operands, converted.
  const Solid ua = boolean::unite(ma, options), ub = boolean::unite(mb, options);
  const double theirs_ms = milliseconds([&] { theirs = io::oracle_boolean(occt_op, ua, ub, options.tolerance); });
  const ModelSummary s_ours = summarize(ours, Tolerance{ours.tolerance});
  const ModelSummary s_theirs = summarize(theirs, Tolerance{options.tolerance});
  io::OracleCheck occt_view;
  occt_view.valid = true;
  if (!ours.solids.empty()) occt_view = io::oracle_check(ours);
  const bool ours_valid = s_ours.valid() && occt_view.valid && occt_view.free_edges == 0;
  const double dv = s_ours.volume - s_theirs.volume;
  if (a.flag("--json")) {
    JsonWriter j(out);
    j.begin_object().key("op").value(name);
    j.key("engine").begin_object().key("volume").value(s_ours.volume).key("milliseconds").value(ours_ms);
    j.key("valid").value(ours_valid).key("patches").value(s_ours.patches).end_object();
    j.key("occt").begin_object().key("volume").value(s_theirs.volume).key("milliseconds").value(theirs_ms);
    j.key("patches").value(s_theirs.patches).end_object();
    j.key("volume_difference").value(dv).key("speedup").value(theirs_ms / ours_ms);
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format("{} of {} and {}\n", name, a.positional()[1], a.positional()[2]);
    out << fmt::format("  engine: volume {:.12g}, {:.1f} ms, {} patches, valid (engine and OCCT): {}\n", s_ours.volume,
                       ours_ms, s_ours.patches, ours_valid ? "yes" : "no");
    out << fmt::format("  OCCT:   volume {:.12g}, {:.1f} ms, {} patches\n", s_theirs.volume, theirs_ms, s_theirs.patches);
    out << fmt::format("  volume difference {:.3g} ({:.3g} relative), OCCT / engine time {:.2f}x\n", dv,
                       dv / std::max(1e-300, std::abs(s_theirs.volume)), theirs_ms / ours_ms);
    for (const std::string& p : occt_view.overruled) {
      out << fmt::format("  OCCT's check said \"{}\": set aside, rays from its point confirm the shells' nesting\n", p);
    }
  }
  return ours_valid ? kExitOk : kExitFailure;
#else
  (void)out;
  (void)err;
  throw Error(ErrorCode::kUnsupported, "brep compare needs OpenCASCADE, which this build does not have");
#endif
}

}  // namespace brep::cli
