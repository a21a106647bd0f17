// brep boolean OP A B -o OUT: union, intersection or difference of two models' solids.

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

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep boolean union|intersection|difference A B -o OUT [--json] [--fuzzy T] [--threads N]
                    [--tolerance-growth G] [--time-limit SEC] [--memory-limit MIB] [--keep-faces]
                    [--schema ap214|ap242]

The Boolean of the solids of A and B (formats: {}; a model with several solids stands for
their union), written to OUT in A's length unit. Prints the result's summary (solids, patches, volume, area, validity) and
the time taken; an empty result is written as an empty model where the format allows it, and
reported.
  --fuzzy T     faces and edges closer than T (model units) are one: near-coincident faces
                merge; the operation and the result's validity use T as the tolerance when it
                exceeds the models' own [0]
  --tolerance-growth G  where the result is not valid at the tolerance (faces just a tolerance
                apart), run again at twice it, up to G times it; the result's tolerance is
                reported; 1 never grows it [4]
  --threads N   surface pairs in parallel; 0 for all cores [0]
  --keep-faces  keep apart the faces of the result that lie in one plane and meet along an
                edge (by default they are one face: two boxes side by side unite into six faces)
  --time-limit SEC  give up with an error after SEC seconds; 0 for no limit [0]
  --memory-limit MIB  give up with an error when the heap has grown by MIB mebibytes; 0 for no limit [0]
  --json        the summary as JSON, with "op", "milliseconds", "tolerance" and the SSI statistics
  --schema      the STEP schema of OUT [ap214]
)";

boolean::Operation operation_of(const std::string& name) {
  if (name == "union") return boolean::Operation::kUnion;
  if (name == "intersection") return boolean::Operation::kIntersection;
  if (name == "difference") return boolean::Operation::kDifference;
  throw UsageError(fmt::format("the operation must be union, intersection or difference, not '{}'", name));
}

const Model& only_solids(const Model& m, const std::string& path) {
  if (m.solids.empty()) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: no closed solid to combine", path));
  }
  return m;
}

}  // namespace

int boolean_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--threads", "--schema", "--time-limit", "--memory-limit", "--fuzzy", "--tolerance-growth"},
                    {"--help", "--json", "--keep-faces"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  a.require_positional(3, "OP, A and B");
  const boolean::Operation op = operation_of(a.positional()[0]);
  const std::optional<std::string> output = a.value("-o");
  if (!output) throw UsageError("expected -o OUT");
  const long threads = a.integer("--threads", 0);
  if (threads < 0) throw UsageError("option '--threads' must not be negative");
  const SaveOptions save = save_options(a.value("--schema"));
  const Model ma = load_model(a.positional()[1], Tolerance{}.linear, false, &err);
  const Model mb = load_model(a.positional()[2], Tolerance{}.linear, false, &err);
  boolean::BooleanOptions options;
  options.tolerance = std::max({ma.tolerance, mb.tolerance, fuzzy_tolerance(a)});
  options.threads = static_cast<int>(threads);
  options.merge_coplanar_faces = !a.flag("--keep-faces");
  options.time_limit = a.number("--time-limit", 0.0);
  if (!(options.time_limit >= 0.0)) throw UsageError("option '--time-limit' must not be negative");
  options.memory_limit = a.mebibytes("--memory-limit", 0);
  options.max_tolerance_growth = a.number("--tolerance-growth", options.max_tolerance_growth);
  if (!(options.max_tolerance_growth >= 1.0) || !std::isfinite(options.max_tolerance_growth)) {
    throw UsageError("option '--tolerance-growth' must be a number of at least 1");
  }
  boolean::BooleanStats stats;
  const auto start = std::chrono::steady_clock::now();
  Model result = boolean::combine(op, only_solids(ma, a.positional()[1]), only_solids(mb, a.positional()[2]), options,
                                  &stats);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.length_unit = ma.length_unit;
  // An empty result is written where the format can hold an empty model (a stale file from an
  // earlier run must not pass for this one's result); where it cannot, that is reported.
  std::string unwritten;
  if (result.solids.empty()) {
    try {
      save_model(*output, result, save);
    } catch (const Error& e) {
      unwritten = e.what();
    }
  } else {
    save_model(*output, result, save);
  }
  const ModelSummary summary = summarize(result, Tolerance{result.tolerance});
  const bool grown = result.tolerance > options.tolerance;
  if (a.flag("--json")) {
    JsonWriter j(out);
    j.begin_object();
    j.key("op").value(boolean::to_string(op));
    j.key("milliseconds").value(ms);
    j.key("tolerance").value(result.tolerance);
    j.key("patch_pairs").value(stats.patch_pairs).key("branches").value(stats.branches).key("cuts").value(stats.cuts);
    j.key("empty").value(result.solids.empty()).key("written").value(unwritten.empty());
    j.key("volume").value(summary.volume).key("area").value(summary.area);
    j.key("patches").value(summary.patches).key("valid").value(summary.valid());
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format("{} of {} and {}: {:.1f} ms, {} patch pairs, {} intersection curves\n", boolean::to_string(op),
                       a.positional()[1], a.positional()[2], ms, stats.patch_pairs, stats.cuts);
    if (grown) {
      out << fmt::format("note: no valid result at the tolerance {:.3g}; made at {:.3g} (--tolerance-growth)\n",
                         options.tolerance, result.tolerance);
    }
    if (result.solids.empty()) {
      out << (unwritten.empty() ? fmt::format("the result is empty: wrote an empty model to {}\n", *output)
                                : fmt::format("the result is empty: nothing written ({})\n", unwritten));
    } else {
      print_text(out, summary, true);
      out << fmt::format("wrote {}\n", *output);
    }
  }
  return summary.valid() ? kExitOk : kExitFailure;
}

}  // namespace brep::cli
