#pragma once
// Ray-traced pictures of trimmed-NURBS models from the exact representation (the seed's
// section 4): primary rays through a pixel grid, the nearest trimmed hit on the exact surfaces,
// shading from the exact normal (key and fill lights, Phong highlights), silhouette and
// face-edge lines, a few samples per pixel, a plain background; or zebra stripes (the
// reflection of a striped environment) for judging continuity across patch boundaries.

#include <array>
#include <cstdint>
#include <vector>

#include "brep/solid.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"

namespace brep::render {

struct RenderOptions {
  int width = 800, height = 600;
  geom::Vec3 view = geom::Vec3(-1, 1, -1).normalized();  // the viewing direction; view_direction("iso")
  Projection projection = Projection::kOrthographic;
  int samples = 4;   // per pixel, on a square grid: 1, 4, 9, 16, ...
  bool zebra = false;
  int zebra_stripes = 12;
  bool lines = true;  // silhouettes and the edges between faces
  // Optional colour per face (numbered as the model numbers them); absent faces get the default.
  std::vector<std::array<std::uint8_t, 3>> face_colors;
  int threads = 0;   // 0: all cores
};

struct RenderStats {
  long rays = 0;
  double seconds = 0.0;  // tracing and shading, after the scene is built
  double scene_seconds = 0.0;
  int leaves = 0;
};

// Throws brep::Error (kInvalidArgument) for a size or sample count out of range.
Image render(const Model& model, const RenderOptions& options = {}, RenderStats* stats = nullptr);

// The camera render() uses: framing the bounding sphere of what the trims keep (the boxes of
// the Bezier pieces not trimmed away), along the options' view.
Camera camera_for(const Model& model, const RenderOptions& options);

// Colours for the faces of a Boolean result by the operand each came from: faces whose surface
// is one of `first`'s surfaces (geometrically: sample points lie on it) get `a`, the others `b`.
std::vector<std::array<std::uint8_t, 3>> colors_by_source(const Model& result, const Model& first,
                                                          std::array<std::uint8_t, 3> a, std::array<std::uint8_t, 3> b);

}  // namespace brep::render
