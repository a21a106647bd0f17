// brep render IN -o OUT.png: a ray-traced picture of a model from its exact surfaces.

#include <cmath>
#include <ostream>
#include <tuple>
#include <sstream>

#include <fmt/format.h>

#include "apps/arguments.hpp"
#include "apps/cli.hpp"
#include "apps/commands.hpp"
#include "apps/model_files.hpp"
#include "base/error.hpp"
#include "base/file_extension.hpp"
#include "render/render.hpp"

namespace brep::cli {

namespace {

constexpr const char* kHelp = R"(usage: brep render IN -o OUT.png [--size WxH] [--view iso|front|top|right|DX,DY,DZ]
                   [--projection ortho|perspective] [--zebra] [--samples N] [--no-lines]
                   [--colors-from A] [--threads N]

Ray-traces IN (formats: {}) from its exact trimmed surfaces, with no tessellation, and
writes a PNG. The camera frames the model's bounding sphere the same way for every model.
  --size WxH          image size in pixels [800x600]
  --view V            iso, front, top, right, or the viewing direction DX,DY,DZ [iso]
  --projection P      ortho or perspective [ortho]
  --zebra             reflection stripes, for judging continuity across face boundaries
  --samples N         samples per pixel, a square: 1, 4, 9, 16 [4]
  --no-lines          no silhouette and face-edge lines
  --colors-from A     colour the faces that come from model A (an operand of the Boolean
                      that made IN) apart from the others
  --threads N         rows in parallel; 0 for all cores [0]
)";

std::pair<int, int> parse_size(const std::string& text) {
  std::istringstream in(text);
  int w = 0, h = 0;
  char x = 0;
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !(in >> std::ws).eof() || w < 1 || h < 1 || w > 16384 || h > 16384) {
    throw UsageError(fmt::format("option '--size' must be WxH with sides from 1 to 16384, not '{}'", text));
  }
  return {w, h};
}

}  // namespace

int render_command(Args args, std::ostream& out, std::ostream& err) {
  const Arguments a(args, {"-o", "--size", "--view", "--projection", "--samples", "--threads", "--colors-from"},
                    {"--help", "--zebra", "--no-lines"});
  if (a.flag("--help")) {
    out << fmt::format(kHelp, model_formats());
    return kExitOk;
  }
  a.require_positional(1, "IN");
  const std::optional<std::string> output = a.value("-o");
  if (!output) throw UsageError("expected -o OUT.png");
  if (lowercase_extension(*output) != ".png") throw UsageError(fmt::format("'{}' is not a .png file", *output));
  render::RenderOptions options;
  if (const auto size = a.value("--size")) std::tie(options.width, options.height) = parse_size(*size);
  try {
    options.view = render::view_direction(a.value("--view").value_or("iso"));
  } catch (const Error& e) {
    throw UsageError(fmt::format("option '--view': {}", e.what()));
  }
  const std::string projection = a.value("--projection").value_or("ortho");
  if (projection == "ortho" || projection == "orthographic") {
    options.projection = render::Projection::kOrthographic;
  } else if (projection == "perspective") {
    options.projection = render::Projection::kPerspective;
  } else {
    throw UsageError(fmt::format("option '--projection' must be ortho or perspective, not '{}'", projection));
  }
  const long samples = a.integer("--samples", 4);
  const long root = std::lround(std::sqrt(static_cast<double>(std::max(1L, samples))));
  if (samples < 1 || samples > 64 || root * root != samples) throw UsageError("option '--samples' must be 1, 4, 9, 16, 25, 36, 49 or 64");
  options.samples = static_cast<int>(samples);
  const long threads = a.integer("--threads", 0);
  if (threads < 0) throw UsageError("option '--threads' must not be negative");
  options.threads = static_cast<int>(threads);
  options.zebra = a.flag("--zebra");
  options.lines = !a.flag("--no-lines");

  const Model model = load_model(a.positional()[0], Tolerance{}.linear, false, &err);
  if (const auto source = a.value("--colors-from")) {
    const Model first = load_model(*source, Tolerance{}.linear, false, &err);
    options.face_colors = render::colors_by_source(model, first, {214, 140, 70}, {90, 140, 210});
  }
  render::RenderStats stats;
  const render::Image image = render::render(model, options, &stats);
  render::write_png(*output, image);
  out << fmt::format("{}: {}x{}, {} samples per pixel, {} rays in {:.1f} ms ({:.2f} M rays/s; scene {:.1f} ms, {} leaves)\n",
                     a.positional()[0], image.width, image.height, options.samples, stats.rays, stats.seconds * 1e3,
                     stats.rays / std::max(stats.seconds, 1e-9) * 1e-6, stats.scene_seconds * 1e3, stats.leaves);
  out << fmt::format("wrote {}\n", *output);
  return kExitOk;
}

}  // namespace brep::cli
