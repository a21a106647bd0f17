// brep convert IN OUT: any model format to any other, by extension.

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

constexpr const char* kHelp = R"(usage: brep convert IN OUT [--schema ap214|ap242] [--tolerance T] [--skip-bad-faces] [--json]

Reads IN and writes OUT, each in the format of its extension: {}
OUT may also be a mesh ({}), tessellated with `brep mesh`'s defaults.
Faces keep their exact NURBS surfaces and trim curves; shared edges stay shared.
  --schema ap214|ap242   the STEP schema of OUT [ap214]
  --tolerance T          the linear tolerance [1e-7] (imported files may raise it to their own)
  --skip-bad-faces       convert the rest when a face of IN cannot be converted (each is reported)
  --json                 print the summary of the model as JSON
OUT is written under a temporary name and renamed: a failure leaves no half-written file.
)";

}  // namespace

int convert_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"--schema", "--tolerance"}, {"--help", "--json", "--skip-bad-faces"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats(), mesh_formats());
    return kExitOk;
  }
  a.require_positional(2, "IN and OUT");
  Tolerance tol;
  tol.linear = a.number("--tolerance", tol.linear);
  if (!(tol.linear > 0.0)) throw UsageError("option '--tolerance' must be positive");
  const SaveOptions save = save_options(a.value("--schema"));
  const std::string& in = a.positional()[0];
  const std::string& to = a.positional()[1];
  const Model model = load_model(in, tol.linear, a.flag("--skip-bad-faces"), &err);
  save_model(to, model, save);
  tol.linear = std::max(tol.linear, model.tolerance);
  const ModelSummary summary = summarize(model, tol);
  if (a.flag("--json")) {
    print_json(out, summary, false);
  } else {
    out << fmt::format("wrote {} to {}\n", in, to);
    print_text(out, summary, false);
  }
  return kExitOk;
}

}  // namespace brep::cli
