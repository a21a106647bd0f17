#pragma once
// Cameras that frame a model's bounding box the same way for every model, so that pictures of
// different models compare: orthographic or perspective, looking along a named view (iso,
// front, top, right) or any direction.

#include <string>

#include "geom/bounding_box.hpp"
#include "pmc/ray.hpp"

namespace brep::render {

enum class Projection { kOrthographic, kPerspective };

struct Camera {
  geom::Vec3 eye;      // perspective: the centre of projection; orthographic: the image plane's centre
  geom::Vec3 forward;  // unit, the viewing direction
  geom::Vec3 right;    // unit, image x
  geom::Vec3 up;       // unit, image y
  double half_width = 1.0, half_height = 1.0;  // of the image plane (ortho) or tan(half angle) (perspective)
  Projection projection = Projection::kOrthographic;

  // The ray through image coordinates x, y in [0, 1] (0, 0 the top left corner).
  pmc::Ray ray(double x, double y) const;
  // World units per pixel at the box's centre, for an image `width` pixels wide.
  double pixel_size(int width, double distance_to_centre) const;
};

// The viewing direction of "iso", "front", "top", "right" or "DX,DY,DZ"; throws brep::Error
// (kInvalidArgument) naming the text otherwise.
geom::Vec3 view_direction(const std::string& view);

// Frames the box's bounding sphere with a small margin, for an image of the given aspect.
Camera frame(const geom::Box3& box, const geom::Vec3& direction, Projection projection, double aspect);

}  // namespace brep::render
