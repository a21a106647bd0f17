// brep intersect A B -o OUT: the intersection curves of every face of A with every face of B.

#include <chrono>
#include <cmath>
#include <iostream>
#include <ostream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/json_writer.hpp"
#include "apps/model_files.hpp"
#include "base/error.hpp"
#include "boolean/cut_curves.hpp"
#include "geom/bounds.hpp"
#include "ssi/ssi.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep intersect A B [-o OUT] [--json] [--tolerance T] [--schema ap214|ap242]

Intersects the untrimmed surface of every face of A with that of every face of B whose boxes
overlap (formats: {}), and writes the branches' fitted 3D curves to OUT (STEP, IGES or BREP),
in A's length unit. Prints a summary: face pairs, branches, contact points, coincident regions,
and the largest deviation of a fitted curve from its surfaces.
  -o OUT          where to write the curves (needed unless --json)
  --tolerance T   surfaces within T of each other everywhere are one (a coincident region);
                  at a nearly constant distance beyond 4 T, where one faces the other, they do
                  not meet (both as the Boolean has it); between, the pair is reported as an
                  ambiguous offset [the larger of the models' tolerances]
  --json          per face pair: the branches (points, closed, ends, deviations, tangential
                  stretches), contact nodes, coincident regions and milliseconds
  --schema        the STEP schema of OUT [ap214]
)";

struct Face {
  const geom::NurbsSurface* surface;
  int solid, index;  // the solid (open shells after the solids) and the face within it
  geom::Box3 box;
};

std::vector<Face> faces_of(const Model& m) {
  std::vector<Face> out;
  int solid = 0;
  for (const std::vector<Solid>* group : {&m.solids, &m.open_shells}) {
    for (const Solid& s : *group) {
      for (std::size_t i = 0; i < s.patches().size(); ++i) {
        const geom::NurbsSurface& surface = s.patches()[i].surface;
        out.push_back({&surface, solid, static_cast<int>(i), geom::tight_box(surface)});
      }
      ++solid;
    }
  }
  return out;
}

const char* end_name(ssi::EndKind k) {
  switch (k) {
    case ssi::EndKind::kBoundary: return "boundary";
    case ssi::EndKind::kContact: return "contact";
    case ssi::EndKind::kClosed: return "closed";
  }
  return "boundary";
}

const char* node_name(ssi::SsiNode::Kind k) {
  switch (k) {
    case ssi::SsiNode::Kind::kTangentPoint: return "tangent_point";
    case ssi::SsiNode::Kind::kCrossing: return "crossing";
    case ssi::SsiNode::Kind::kTangentContact: return "tangent_contact";
  }
  return "tangent_point";
}

void write_pair(JsonWriter& j, const Face& fa, const Face& fb, const ssi::SsiResult& r, double ms) {
  j.begin_object();
  j.key("a").begin_object().key("solid").value(fa.solid).key("face").value(fa.index).end_object();
  j.key("b").begin_object().key("solid").value(fb.solid).key("face").value(fb.index).end_object();
  j.key("milliseconds").value(ms);
  j.key("branches").begin_array();
  for (const ssi::SsiBranch& b : r.branches) {
    j.begin_object();
    j.key("points").value(b.points.size());
    j.key("closed").value(b.closed);
    j.key("start").value(end_name(b.start)).key("end").value(end_name(b.end));
    j.key("curve_deviation").value(b.curve_deviation);
    j.key("pcurve_a_deviation").value(b.pcurve_a_deviation);
    j.key("pcurve_b_deviation").value(b.pcurve_b_deviation);
    j.key("fit_converged").value(b.fit_converged);
    j.key("tangential").begin_array();
    for (const auto& [first, last] : b.tangential) j.begin_array().value(first).value(last).end_array();
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("nodes").begin_array();
  for (const ssi::SsiNode& n : r.nodes) {
    j.begin_object().key("kind").value(node_name(n.kind));
    j.key("point").begin_array().value(n.at.point.x()).value(n.at.point.y()).value(n.at.point.z()).end_array();
    j.key("branches").begin_array();
    for (int b : n.branches) j.value(b);
    j.end_array().end_object();
  }
  j.end_array();
  j.key("regions").value(r.regions.size());
  j.end_object();
}

}  // namespace

int intersect_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--schema", "--tolerance"}, {"--help", "--json"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  a.require_positional(2, "A and B");
  const std::optional<std::string> output = a.value("-o");
  if (!output && !a.flag("--json")) throw UsageError("expected -o OUT (or --json)");
  const SaveOptions save = save_options(a.value("--schema"));
  const Model ma = load_model(a.positional()[0], Tolerance{}.linear, false, &err);
  const Model mb = load_model(a.positional()[1], Tolerance{}.linear, false, &err);
  const std::vector<Face> fa = faces_of(ma), fb = faces_of(mb);
  const double tol = a.number("--tolerance", std::max(ma.tolerance, mb.tolerance));
  if (!(tol > 0.0) || !std::isfinite(tol)) throw UsageError("option '--tolerance' must be positive");
  ssi::SsiOptions options;
  options.coincidence_distance = tol;
  options.apart_distance = boolean::kOffsetReach * tol;
  int ambiguous = 0;

  std::vector<geom::NurbsCurve3> curves;
  int pairs = 0, branches = 0, nodes = 0, regions = 0;
  double worst = 0.0;
  JsonWriter j(out);
  if (a.flag("--json")) j.begin_object().key("pairs").begin_array();
  for (const Face& x : fa) {
    for (const Face& y : fb) {
      if (!x.box.overlaps(y.box, std::max(ma.tolerance, mb.tolerance))) continue;
      const auto start = std::chrono::steady_clock::now();
      ssi::SsiResult r;
      try {
        r = ssi::intersect(*x.surface, *y.surface, options);
      } catch (const Error& e) {
        throw Error(e.code(), fmt::format("{} solid {} face {} with {} solid {} face {}: {}", a.positional()[0],
                                          x.solid, x.index, a.positional()[1], y.solid, y.index, e.what()));
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      ++pairs;
      branches += static_cast<int>(r.branches.size());
      nodes += static_cast<int>(r.nodes.size());
      regions += static_cast<int>(r.regions.size());
      ambiguous += r.ambiguous_offset ? 1 : 0;
      for (const ssi::SsiBranch& b : r.branches) {
        curves.push_back(b.curve);
        worst = std::max({worst, b.curve_deviation, b.pcurve_a_deviation, b.pcurve_b_deviation});
      }
      if (a.flag("--json")) write_pair(j, x, y, r, ms);
    }
  }
  if (output) {
    if (curves.empty()) throw Error(ErrorCode::kInvalidArgument, fmt::format("{}: the faces do not intersect: no curve to write", *output));
    save_curves(*output, curves, ma.length_unit, save);
  }
  if (a.flag("--json")) {
    j.end_array();
    j.key("face_pairs").value(pairs).key("branches").value(branches).key("nodes").value(nodes);
    j.key("regions").value(regions).key("ambiguous_offsets").value(ambiguous).key("max_deviation").value(worst);
    j.end_object();
    out << "\n";
  } else {
    out << fmt::format("{} face pairs: {} branches, {} contact points, {} coincident regions; largest deviation {:.3g}\n",
                       pairs, branches, nodes, regions, worst);
    if (ambiguous > 0) {
      out << fmt::format("{} face pairs lie parallel between {:.3g} and {:.3g} apart: neither one surface nor two "
                         "(see --tolerance)\n",
                         ambiguous, tol, boolean::kOffsetReach * tol);
    }
    if (output) out << fmt::format("wrote {} curves to {}\n", curves.size(), *output);
  }
  return kExitOk;
}

}  // namespace brep::cli
