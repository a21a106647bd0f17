#pragma once
// The zebra picture the connection examples write: stripes of reflected light that run
// smoothly across a G1 joint and kink across a G0 one.

#include <string>

#include "brep/solid.hpp"
#include "render/image.hpp"
#include "render/render.hpp"

namespace brep::examples {

inline void write_zebra_png(const Model& m, const std::string& path, const geom::Vec3& view) {
  render::RenderOptions o;
  o.width = 800;
  o.height = 640;
  o.zebra = true;
  o.zebra_stripes = 18;
  o.lines = false;
  o.samples = 4;
  o.view = view.normalized();
  render::write_png(path, render::render(m, o));
}

}  // namespace brep::examples
