#include "apps/model_summary.hpp"

#include <ostream>

#include <fmt/format.h>

#include "apps/json_writer.hpp"
#include "brep/mass_properties.hpp"
#include "geom/bounds.hpp"
#include "pmc/shell_placement.hpp"

namespace brep::cli {

namespace {

void add_solid(ModelSummary& s, const Solid& solid, const std::string& label, const Tolerance& tol, bool closed) {
  s.patches += static_cast<int>(solid.patches().size());
  s.loops += solid.loop_count();
  s.edges += static_cast<int>(solid.edges().size());
  for (const TrimmedPatch& p : solid.patches()) s.bbox.extend(geom::tight_box(p.surface));
  if (closed) {
    const MassProperties m = mass_properties(solid);
    s.volume += m.volume;
    s.area += m.area;
  } else {
    for (const TrimmedPatch& p : solid.patches()) s.area += patch_area(p);
  }
  for (Defect d : closed ? pmc::solid_defects(solid, tol) : check(solid, tol)) {
    // An open shell is open by nature: only its other defects count.
    if (!closed && d.kind == DefectKind::kUnmatchedEdge) continue;
    d.message = label + ": " + d.message;
    s.defects.push_back(std::move(d));
  }
}

}  // namespace

ModelSummary summarize(const Model& model, const Tolerance& tol) {
  ModelSummary s;
  s.solids = static_cast<int>(model.solids.size());
  s.open_shells = static_cast<int>(model.open_shells.size());
  s.length_unit = model.length_unit;
  for (std::size_t i = 0; i < model.solids.size(); ++i) {
    add_solid(s, model.solids[i], fmt::format("solid {}", i), tol, true);
  }
  for (std::size_t i = 0; i < model.open_shells.size(); ++i) {
    add_solid(s, model.open_shells[i], fmt::format("shell {}", i), tol, false);
  }
  return s;
}

void print_text(std::ostream& out, const ModelSummary& s, bool with_mass) {
  out << fmt::format("solids: {}\nopen shells: {}\npatches: {}\nloops: {}\nedges: {}\n", s.solids, s.open_shells,
                     s.patches, s.loops, s.edges);
  out << "unit: " << s.length_unit << "\n";
  if (with_mass) out << fmt::format("volume: {:.12g}\narea: {:.12g}\n", s.volume, s.area);
  if (!s.bbox.is_empty()) {
    out << fmt::format("bbox: [{:.9g}, {:.9g}, {:.9g}] - [{:.9g}, {:.9g}, {:.9g}]\n", s.bbox.min.x(), s.bbox.min.y(),
                       s.bbox.min.z(), s.bbox.max.x(), s.bbox.max.y(), s.bbox.max.z());
  }
  out << "valid: " << (s.valid() ? "yes" : "no") << "\n";
  for (const Defect& d : s.defects) out << "defect: " << to_string(d.kind) << ": " << d.message << "\n";
}

void print_json(std::ostream& out, const ModelSummary& s, bool with_mass) {
  JsonWriter j(out);
  j.begin_object();
  j.key("solids").value(s.solids);
  j.key("open_shells").value(s.open_shells);
  j.key("patches").value(s.patches);
  j.key("loops").value(s.loops);
  j.key("edges").value(s.edges);
  j.key("unit").value(s.length_unit);
  if (with_mass) {
    j.key("volume").value(s.volume);
    j.key("area").value(s.area);
  }
  j.key("bbox").begin_array();
  if (!s.bbox.is_empty()) {
    for (double x : {s.bbox.min.x(), s.bbox.min.y(), s.bbox.min.z(), s.bbox.max.x(), s.bbox.max.y(), s.bbox.max.z()}) {
      j.value(x);
    }
  }
  j.end_array();
  j.key("valid").value(s.valid());
  j.key("defects").begin_array();
  for (const Defect& d : s.defects) {
    j.begin_object();
    j.key("kind").value(to_string(d.kind));
    j.key("patch").value(d.patch);
    j.key("loop").value(d.loop);
    j.key("segment").value(d.segment);
    j.key("message").value(d.message);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace brep::cli
