// brep connect A B -o OUT: a smooth connection surface between a trimmed face of A and one of
// B, along one trim loop of each (Zhang and Cheng).

#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/model_files.hpp"
#include "base/error.hpp"
#include "connect/connect.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep connect A B -o OUT [--w1 W] [--w2 W] [--eps E] [--weights a,b,c] [--loop-a K]
                    [--loop-b K] [--spans N] [--method M] [--energy E] [--deform D] [--schema S] [--json]

Connects the first face of A to the first face of B (formats: {}) by a smooth surface along
one trim loop of each: connection curves built on both faces and aligned, fitted to the faces
(a face the fit misses by more than 1e-7 of the model's size is first deformed, minimally and
with its other trims kept exactly in place, to hold its curve), bicubic blends with tension
control joined C1 to each other and G1 to both faces at points closer than eps, smoothed by
thin-plate energy under those constraints. Writes the connection surface and the two faces,
trimmed at the curves, as one open shell to OUT (any model or mesh format by its extension). On a face closed on
itself (a cylinder wall, whose loop runs along both ends and the seam) the connection runs once
around it along the end that faces the other face, across the seam.
  --w1 W, --w2 W      tension at face A and at face B, in (0, 1] [0.5]
  --eps E             alignment distance along the curves [1/48 of the shorter loop]
  --weights a,b,c     thin-plate weights: bending, stretching, spring [1,0.1,0.01]
  --loop-a K          the loop of A's face [its first inner loop, else its outer loop]
  --loop-b K          the loop of B's face [likewise]
  --spans N           spans of every blend across, from A to B [4]
  --method M          optimized (the method) or hermite (Filip's blending, the baseline) [optimized]
  --energy E          shape (the surface's own bending and stretching) or displacement (the
                      change from the initial blends, as the paper states it) [shape]
  --deform D          needed (only a face its fitted curve misses) or always (both faces, as the
                      paper does) [needed]
  --schema S          STEP schema: ap214 or ap242 [ap214]
  --json              print the quality figures as JSON
Prints the gap (G0) and the normals' angle (G1) across both curves, the continuity between
blends, the thin-plate energy, which faces were deformed and how far each face and its other
trims moved; warns when the tension breaks the shape guideline w1 D0 + w2 D1 <= 3 Hs.
)";

const TrimmedPatch& first_face(const Model& m, const std::string& path) {
  for (const std::vector<Solid>* group : {&m.solids, &m.open_shells}) {
    for (const Solid& s : *group) {
      if (!s.patches().empty()) return s.patches().front();
    }
  }
  throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: the model has no face", path));
}

// The first inner loop (a lake), else the outer loop.
int default_loop(const TrimmedPatch& p) {
  for (int l = 0; l < p.region.size(); ++l) {
    if (!p.region.nodes()[static_cast<std::size_t>(l)].island()) return l;
  }
  return 0;
}

connect::EnergyWeights parse_weights(const std::optional<std::string>& text) {
  connect::EnergyWeights w;
  if (!text) return w;
  double a = 0, b = 0, c = 0;
  char comma1 = 0, comma2 = 0;
  std::istringstream in(*text);
  if (!(in >> a >> comma1 >> b >> comma2 >> c) || comma1 != ',' || comma2 != ',' || !in.eof() || a < 0 || b < 0 || c < 0 ||
      a + b + c <= 0) {
    throw UsageError(fmt::format("option '--weights' expects three non-negative numbers a,b,c, got '{}'", *text));
  }
  return {.bending = a, .stretching = b, .spring = c};
}

}  // namespace

int connect_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--w1", "--w2", "--eps", "--weights", "--loop-a", "--loop-b", "--spans", "--method", "--energy",
                           "--deform", "--schema"},
                    {"--help", "--json"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  a.require_positional(2, "A and B");
  const std::optional<std::string> output = a.value("-o");
  if (!output) throw UsageError("expected -o OUT");
  connect::ConnectOptions options;
  options.tension = {a.number("--w1", 0.5), a.number("--w2", 0.5)};
  for (double w : {options.tension.w1, options.tension.w2}) {
    if (!(w > 0.0 && w <= 1.0)) throw UsageError(fmt::format("tension {} is outside (0, 1]", w));
  }
  options.eps = a.number("--eps", 0.0);
  if (a.value("--eps") && !(options.eps > 0.0)) throw UsageError("option '--eps' must be positive");
  options.weights = parse_weights(a.value("--weights"));
  options.spans_v = static_cast<int>(a.integer("--spans", 4));
  if (options.spans_v < 1 || options.spans_v > 64) throw UsageError("option '--spans' must be in [1, 64]");
  const std::string method = a.value("--method").value_or("optimized");
  if (method != "optimized" && method != "hermite") throw UsageError("option '--method' is optimized or hermite");
  options.method = method == "hermite" ? connect::BlendMethod::kHermite : connect::BlendMethod::kOptimized;
  const std::string energy = a.value("--energy").value_or("shape");
  if (energy != "shape" && energy != "displacement") throw UsageError("option '--energy' is shape or displacement");
  options.target = energy == "shape" ? connect::EnergyTarget::kShape : connect::EnergyTarget::kDisplacement;
  const std::string deform = a.value("--deform").value_or("needed");
  if (deform != "needed" && deform != "always") throw UsageError("option '--deform' is needed or always");
  options.deformation = deform == "always" ? connect::FaceDeformation::kAlways : connect::FaceDeformation::kWhereNeeded;
  const SaveOptions save = save_options(a.value("--schema"));

  const std::string pa = a.positional()[0], pb = a.positional()[1];
  const Model ma = load_model(pa, Tolerance{}.linear, false, &err);
  const Model mb = load_model(pb, Tolerance{}.linear, false, &err);
  const TrimmedPatch& fa = first_face(ma, pa);
  const TrimmedPatch& fb = first_face(mb, pb);
  const int la = static_cast<int>(a.integer("--loop-a", default_loop(fa)));
  const int lb = static_cast<int>(a.integer("--loop-b", default_loop(fb)));
  // A face closed in u (a cylinder wall) offers both ends of its loop: the one facing the other
  // face is taken.
  auto candidates = [](const TrimmedPatch& f, int loop, const std::string& path) {
    std::vector<connect::BaseFace> ends = connect::ends_around(f, loop, 8);
    if (ends.empty()) ends.push_back(connect::base_face(f, loop, 8, path));
    return ends;
  };
  const auto [ba, bb] = connect::facing(candidates(fa, la, pa), candidates(fb, lb, pb));
  const connect::Connection c = [&] {
    try {
      return connect::connect_faces(ba, bb, options);
    } catch (const Error& e) {
      // The library says "face 0" and "face 1": name the files.
      std::string what = e.what();
      for (const auto& [from, to] : {std::pair{std::string("face 0"), pa}, std::pair{std::string("face 1"), pb}}) {
        for (std::size_t at = what.find(from); at != std::string::npos; at = what.find(from, at + to.size())) {
          what.replace(at, from.size(), to);
        }
      }
      throw Error(e.code(), what);
    }
  }();
  Model result;
  result.length_unit = ma.length_unit;
  result.tolerance = std::max(ma.tolerance, 10 * std::max(c.quality.g0_max, std::max(c.bases[0].gap, c.bases[1].gap)));
  result.open_shells.push_back(connect::connection_shell(c, fa, la, fb, lb, result.tolerance));
  save_model(*output, result, save);

  const connect::ConnectionQuality& q = c.quality;
  if (!c.warning.empty()) err << "warning: " << c.warning << "\n";
  if (a.flag("--json")) {
    JsonWriter j(out);
    j.begin_object();
    j.key("segments").value(c.curves.segments).key("blends").value(c.net.pieces());
    j.key("g0_max").value(q.g0_max).key("g0_rms").value(q.g0_rms);
    j.key("g1_constraint_degrees").value(q.g1_constraint_degrees).key("g1_max_degrees").value(q.g1_max_degrees);
    j.key("interior_c1").value(q.interior_c1).key("interior_g1_degrees").value(q.interior_g1_degrees);
    j.key("energy").value(q.energy);
    j.key("deformed_a").value(c.bases[0].deformed).key("deformed_b").value(c.bases[1].deformed);
    j.key("displacement_a").value(c.bases[0].displacement).key("displacement_b").value(c.bases[1].displacement);
    j.key("trims_moved_a").value(c.bases[0].held_displacement).key("trims_moved_b").value(c.bases[1].held_displacement);
    j.key("unknowns").value(c.unknowns).key("constraints").value(c.constraints);
    j.key("warning").value(c.warning).key("output").value(*output);
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format(
        "connection: {} aligned segments, {} blends ({} unknowns, {} constraints)\n"
        "G0: max {:.3g}, rms {:.3g}\nG1: {:.3g} degrees at the constraint points, {:.3g} degrees at most along the curves\n"
        "between blends: C1 jump {:.3g}, normals within {:.3g} degrees\nthin-plate energy {:.9g}\n"
        "faces deformed: A {}, B {}; moved at most {:.3g} (A) and {:.3g} (B), their other trims {:.3g} and {:.3g}\n"
        "wrote {}\n",
        c.curves.segments, c.net.pieces(), c.unknowns, c.constraints, q.g0_max, q.g0_rms, q.g1_constraint_degrees,
        q.g1_max_degrees, q.interior_c1, q.interior_g1_degrees, q.energy, c.bases[0].deformed ? "yes" : "no",
        c.bases[1].deformed ? "yes" : "no", c.bases[0].displacement, c.bases[1].displacement, c.bases[0].held_displacement,
        c.bases[1].held_displacement, *output);
  }
  return kExitOk;
}

}  // namespace brep::cli
