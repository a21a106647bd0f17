// A hierarchical spline surface (hss/) edited on three levels: a gently bent bicubic panel
// gets a plateau and a dent (level 1), a cap on the plateau and two ridges in the dent (level
// 2), and a spike on the cap (level 3). Each level is a rectangular trimmed patch refined from
// the one above; only control points inside each level's fixed frame move, so every level
// meets the one around it C^2, as the report's derivative jumps show. Run:
//   hss_panel out/
// It writes out/hss_panel.btx, out/hss_panel.step (when built with OCCT), out/hss_panel.png
// (levels coloured) and out/hss_panel_zebra.png (zebra stripes run smoothly across levels).

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "brep/text_format.hpp"
#include "brep/validity.hpp"
#include "hss/continuity.hpp"
#include "hss/hierarchical_surface.hpp"
#include "hss/trimmed_levels.hpp"
#include "render/image.hpp"
#include "render/render.hpp"
#if BREP_WITH_OCCT
#include "io_step/export.hpp"
#endif

using namespace brep;
using geom::Vec3;

namespace {

// The base: 7 x 5 bicubic spans over [0, 7] x [0, 5], bent along u.
geom::NurbsSurface bent_panel() {
  const int nu = 10, nv = 8;
  std::vector<double> ku{0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7};
  std::vector<double> kv{0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
  std::vector<Vec3> points;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double x = 7.0 * i / (nu - 1), y = 5.0 * j / (nv - 1);
      points.emplace_back(x, y, -0.06 * (x - 3.5) * (x - 3.5));
    }
  }
  return geom::NurbsSurface(3, 3, ku, kv, nu, nv, points);
}

// Lifts the movable points of a patch by `height` times a smooth bump over its movable range.
void lift(hss::HierarchicalSurface& h, int patch, double height) {
  const hss::ControlRange m = h.movable(patch);
  auto bump = [](int k, int lo, int hi) {
    const double t = (k - lo + 1.0) / (hi - lo + 1.0);  // in (0, 1)
    return std::sin(std::acos(-1.0) * t);
  };
  for (int i = m.i0; i < m.i1; ++i) {
    for (int j = m.j0; j < m.j1; ++j) {
      h.move_control_point(patch, i, j, Vec3(0, 0, height * bump(i, m.i0, m.i1) * bump(j, m.j0, m.j1)));
    }
  }
}

hss::HierarchicalSurface edited_panel() {
  hss::HierarchicalSurface h(bent_panel());
  const int plateau = h.refine(0, {1.0, 4.0, 1.0, 4.0});
  const int dent = h.refine(0, {4.5, 6.5, 0.5, 3.0});
  lift(h, plateau, 0.6);
  lift(h, dent, -0.5);
  const int cap = h.refine(plateau, {2.0, 3.0, 2.0, 3.0});
  const int ridge_a = h.refine(dent, {4.8, 5.4, 1.0, 2.5});
  const int ridge_b = h.refine(dent, {5.6, 6.2, 1.0, 2.5});
  lift(h, cap, 0.35);
  lift(h, ridge_a, 0.25);
  lift(h, ridge_b, 0.25);
  const int spike = h.refine(cap, {2.3, 2.7, 2.3, 2.7});
  lift(h, spike, 0.4);
  return h;
}

void report(const hss::HierarchicalSurface& h, const hss::TrimmedLevels& levels) {
  fmt::print("hierarchical spline surface: {} patches on {} levels below the base\n", h.patch_count(), h.depth());
  for (int p = 0; p < h.patch_count(); ++p) {
    const hss::ControlRange m = h.movable(p);
    fmt::print("  patch {} level {} parent {:>2} rect {:<28} net {:>2} x {:<2} movable {}\n", p, h.level(p), h.parent(p),
               h.rect(p).to_string(), h.surface(p).count_u(), h.surface(p).count_v(), m.count());
  }
  double area = 0.0, domain = 0.0;
  for (const TrimmedPatch& f : levels.shell.patches()) {
    area += patch_area(f);
    domain += f.region.area();
  }
  int free_edges = 0, other_defects = 0;
  for (const Defect& d : check(levels.shell)) (d.kind == DefectKind::kUnmatchedEdge ? free_edges : other_defects)++;
  fmt::print("trimmed shell: {} faces, {} edges ({} free, along the domain's sides), {} other defects\n",
             levels.shell.patches().size(), levels.shell.edges().size(), free_edges, other_defects);
  fmt::print("regions cover {:.15g} of the domain's {:.15g}; surface area {:.6f}\n", domain, h.rect(0).area(), area);
  for (int order = 0; order <= 3; ++order) {
    fmt::print("largest jump of order-{} derivatives across level boundaries: {:.3g}{}\n", order,
               hss::largest_derivative_jump(levels, order), order < 3 ? "" : "  (bicubic: C2, the third may jump)");
  }
}

void write_pictures(const Model& model, const hss::TrimmedLevels& levels, const hss::HierarchicalSurface& h,
                    const std::string& dir) {
  static const std::array<std::uint8_t, 3> kLevelColors[] = {{150, 160, 175}, {214, 140, 70}, {90, 160, 110}, {200, 80, 90}};
  render::RenderOptions options;
  options.width = 960;
  options.height = 640;
  options.view = Vec3(-0.6, 1.0, -0.9).normalized();
  options.samples = 9;
  for (int patch : levels.patch_of_face) options.face_colors.push_back(kLevelColors[std::min(3, h.level(patch))]);
  render::write_png(dir + "/hss_panel.png", render::render(model, options));
  options.zebra = true;
  options.zebra_stripes = 16;
  options.lines = false;
  render::write_png(dir + "/hss_panel_zebra.png", render::render(model, options));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: hss_panel OUT_DIR\n"
                 "Builds a three-level hierarchical spline surface edit and writes OUT_DIR/hss_panel.btx, .step\n"
                 "(with OCCT), .png (levels coloured) and _zebra.png.\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    const hss::HierarchicalSurface h = edited_panel();
    const hss::TrimmedLevels levels = hss::trimmed_levels(h);
    report(h, levels);
    Model model;
    model.open_shells.push_back(levels.shell);
    save_text(dir + "/hss_panel.btx", model);
#if BREP_WITH_OCCT
    io::export_model(dir + "/hss_panel.step", model);
#endif
    write_pictures(model, levels, h, dir);
    fmt::print("wrote {}/hss_panel.btx{}, hss_panel.png, hss_panel_zebra.png\n", dir, BREP_WITH_OCCT ? ", hss_panel.step" : "");
  } catch (const Error& e) {
    std::cerr << "hss_panel: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
