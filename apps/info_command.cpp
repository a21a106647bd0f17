// brep info FILE [--json] and brep check FILE [--json].

#include <algorithm>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/model_files.hpp"
#include "apps/model_summary.hpp"

namespace brep::cli {

namespace {

constexpr const char* kInfoHelp = R"(usage: brep info FILE [--json] [--tolerance T] [--skip-bad-faces]

Prints the model's solids, patches, loops, edges, volume, area, bounding box and validity
(with every defect). Formats: {}
--tolerance T: the linear tolerance (default 1e-7; imported files may raise it to their own).
--skip-bad-faces: import the rest of a file when a face cannot be converted (each is reported).
)";

constexpr const char* kCheckHelp = R"(usage: brep check FILE [--json] [--tolerance T] [--skip-bad-faces]

Checks the model's validity and lists every defect with its patch, loop and segment: loops that
do not close or leave their domain, edges without twins or with twins apart or running the same
way, and a solid's shells (one outer shell; every void inside it and outside the other voids).
Exit status: 0 valid, 1 invalid. Formats: {}
)";

int report(Args args, std::ostream& out, std::ostream& err, const char* help, bool with_mass) {
  const Arguments a(args, {"--tolerance"}, {"--help", "--json", "--skip-bad-faces"});
  if (a.flag("--help")) {
    out << fmt::format(fmt::runtime(help), model_formats());
    return kExitOk;
  }
  a.require_positional(1, "FILE");
  Tolerance tol;
  tol.linear = a.number("--tolerance", tol.linear);
  if (!(tol.linear > 0.0)) throw UsageError("option '--tolerance' must be positive");
  const Model model = load_model(a.positional()[0], tol.linear, a.flag("--skip-bad-faces"), &err);
  tol.linear = std::max(tol.linear, model.tolerance);
  const ModelSummary summary = summarize(model, tol);
  if (a.flag("--json")) {
    print_json(out, summary, with_mass);
  } else {
    print_text(out, summary, with_mass);
  }
  return summary.valid() ? kExitOk : kExitFailure;
}

}  // namespace

int info_command(Args args, std::ostream& out, std::ostream& err) {
  report(args, out, err, kInfoHelp, true);
  return kExitOk;  // info describes; only check judges
}

int check_command(Args args, std::ostream& out, std::ostream& err) {
  return report(args, out, err, kCheckHelp, false);
}

}  // namespace brep::cli
