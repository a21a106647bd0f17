// brep trim IN LOOPS -o OUT: a face's surface trimmed by closed curves the user draws in its
// parameter domain (islands and lakes), without a set operation.

#include <cmath>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/loops_reader.hpp"
#include "apps/model_files.hpp"
#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/user_trimming.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep trim IN LOOPS -o OUT [--face K] [--tolerance T] [--schema S] [--json]

Trims the untrimmed surface of face K of IN (formats: {}) by the closed curves in LOOPS,
drawn in the surface's parameter domain, and writes the one trimmed face to OUT (any model
or mesh format by its extension) as an open shell.
LOOPS has one curve per line (blank lines and lines starting with '#' are skipped):
  island|lake polygon u1 v1 u2 v2 u3 v3 ...   the polygon through the points, closed
  island|lake spline u1 v1 u2 v2 u3 v3 ...    the closed C2 cubic through the points
  island|lake circle u v r                    the circle about (u, v) of radius r
Islands keep their inside, lakes remove theirs; curves nest to any depth (an island in a lake
in an island) and may be drawn in either orientation. Curves that are not closed, leave the
domain, cross themselves or each other, or whose roles contradict their nesting are refused
with the line named.
  --face K        the face, numbered over the solids' faces then the open shells' [0]
  --tolerance T   parametric tolerance for closure and crossings [1e-9]
  --schema S      STEP schema: ap214 or ap242 [ap214]
  --json          print the face's figures as JSON
OUT is written under a temporary name and renamed: a failure leaves no half-written file.
)";

// The face numbered as `brep info` and `brep render` number them.
const TrimmedPatch& face_of(const Model& model, long k, const std::string& source) {
  long seen = 0;
  for (const std::vector<Solid>* group : {&model.solids, &model.open_shells}) {
    for (const Solid& s : *group) {
      for (const TrimmedPatch& p : s.patches()) {
        if (seen++ == k) return p;
      }
    }
  }
  throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: no face {}; the model has {} faces", source, k, seen));
}

// The library names curves by index ("trim curve 3 ...", "trim loops 1 and 2 cross"): put
// their file and line in front.
[[noreturn]] void rethrow_with_lines(const Error& e, const std::vector<DrawnCurve>& curves) {
  const std::string what = e.what();
  static const std::regex named(R"(trim (?:curve|loops?) (\d+)(?: and (\d+))?)");
  std::smatch m;
  std::string where;
  if (std::regex_search(what, m, named)) {
    for (std::size_t g = 1; g < m.size(); ++g) {
      if (!m[g].matched) continue;
      const std::size_t k = std::stoul(m[g].str());
      if (k < curves.size()) where += (where.empty() ? "" : ", ") + curves[k].where;
    }
  }
  throw Error(e.code(), where.empty() ? what : fmt::format("{}: {}", where, what));
}

}  // namespace

int trim_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--face", "--tolerance", "--schema"}, {"--help", "--json"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  a.require_positional(2, "IN and LOOPS");
  const std::optional<std::string> output = a.value("-o");
  if (!output) throw UsageError("expected -o OUT");
  const long face = a.integer("--face", 0);
  if (face < 0) throw UsageError("option '--face' must not be negative");
  const double tol = a.number("--tolerance", 1e-9);
  if (!(tol > 0.0)) throw UsageError("option '--tolerance' must be positive");
  const SaveOptions save = save_options(a.value("--schema"));

  const std::string in = a.positional()[0];
  const std::string loops_path = a.positional()[1];
  const Model model = load_model(in, Tolerance{}.linear, false, &err);
  const geom::NurbsSurface& surface = face_of(model, face, in).surface;
  std::ifstream file(loops_path);
  if (!file) throw Error(ErrorCode::kIo, fmt::format("{}: cannot open", loops_path));
  const std::vector<DrawnCurve> drawn = read_loops(file, loops_path);
  std::vector<UserTrimCurve> curves;
  for (const DrawnCurve& d : drawn) curves.push_back(d.curve);
  TrimmedPatch patch{.surface = surface, .region = {}, .reversed = false};
  try {
    patch = trim_surface(surface, curves, tol);
  } catch (const Error& e) {
    rethrow_with_lines(e, drawn);
  }
  Model result;
  result.tolerance = model.tolerance;
  result.length_unit = model.length_unit;
  result.open_shells.push_back(single_face_shell(patch, model.tolerance));
  save_model(*output, result, save);

  const double area = patch_area(patch);
  int islands = 0;
  for (const CsgNode& n : patch.region.nodes()) islands += n.island();
  if (a.flag("--json")) {
    JsonWriter j(out);
    j.begin_object();
    j.key("face").value(face).key("loops").value(patch.region.size()).key("islands").value(islands);
    j.key("domain_area").value(patch.region.area()).key("area").value(area);
    j.key("output").value(*output);
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format("face {} of {} trimmed by {} loops ({} islands): area {:.9g} ({:.9g} of the domain)\nwrote {}\n",
                       face, in, patch.region.size(), islands, area, patch.region.area(), *output);
  }
  return kExitOk;
}

}  // namespace brep::cli
