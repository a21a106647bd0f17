// brep classify SOLID [POINTS]: in, on or out for every point.

#include <cmath>
#include <fstream>
#include <iostream>
#include <istream>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/model_files.hpp"
#include "apps/points_reader.hpp"
#include "base/error.hpp"
#include "pmc/classify.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep classify SOLID [POINTS] [--json] [--tolerance T] [--threads N]

Classifies points against the solids of SOLID (formats: {}): prints one line per point, in
order: "in", "on" (within the tolerance of the boundary) or "out". A point is in a model with
several solids when it is in one of them, on when on one (and in none).
POINTS is a file with one "x y z" per line (blank lines and lines starting with '#' are
skipped); without it, or with "-", points are read from standard input.
  --tolerance T   the boundary band [the model's tolerance, at least 1e-7]
  --threads N     0 for all cores [0]
  --json          {{"points": n, "in": ..., "on": ..., "out": ..., "results": [...]}}
)";

const char* word(Containment c) {
  switch (c) {
    case Containment::kIn: return "in";
    case Containment::kOn: return "on";
    case Containment::kOut: return "out";
  }
  return "out";
}

}  // namespace

int classify_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"--tolerance", "--threads"}, {"--help", "--json"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  if (a.positional().empty() || a.positional().size() > 2) throw UsageError("expected SOLID and optionally POINTS");
  const long threads = a.integer("--threads", 0);
  if (threads < 0) throw UsageError("option '--threads' must not be negative");
  const Model model = load_model(a.positional()[0], Tolerance{}.linear, false, &err);
  if (model.solids.empty()) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: the model has no closed solid to classify against",
                                                         a.positional()[0]));
  }
  const double tol = a.number("--tolerance", model.tolerance);
  if (!(tol > 0.0)) throw UsageError("option '--tolerance' must be positive");
  std::vector<geom::Vec3> points;
  const std::string source = a.positional().size() == 2 ? a.positional()[1] : "-";
  if (source == "-") {
    points = read_points(std::cin, "standard input");
  } else {
    std::ifstream file(source);
    if (!file) throw Error(ErrorCode::kIo, fmt::format("{}: cannot open", source));
    points = read_points(file, source);
  }
  std::vector<Containment> result(points.size(), Containment::kOut);
  for (const Solid& solid : model.solids) {
    const pmc::SolidClassifier classifier(solid, {tol});
    const std::vector<Containment> here = classifier.classify(points, static_cast<int>(threads));
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (here[i] == Containment::kIn || (here[i] == Containment::kOn && result[i] == Containment::kOut)) {
        result[i] = here[i];
      }
    }
  }
  if (a.flag("--json")) {
    int counts[3] = {0, 0, 0};
    for (Containment c : result) ++counts[static_cast<int>(c)];
    JsonWriter j(out);
    j.begin_object();
    j.key("points").value(static_cast<long>(points.size()));
    j.key("in").value(static_cast<long>(counts[static_cast<int>(Containment::kIn)]));
    j.key("on").value(static_cast<long>(counts[static_cast<int>(Containment::kOn)]));
    j.key("out").value(static_cast<long>(counts[static_cast<int>(Containment::kOut)]));
    j.key("results").begin_array();
    for (Containment c : result) j.value(word(c));
    j.end_array();
    j.end_object();
    out << "\n";
  } else {
    std::string text;
    for (Containment c : result) (text += word(c)) += '\n';
    out << text;
  }
  return kExitOk;
}

}  // namespace brep::cli
