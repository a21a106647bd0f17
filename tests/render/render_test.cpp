// Pictures whose pixels the geometry predicts: a sphere's disk, a box's rectangle, a drilled
// box's hole; deterministic bytes; PNG files read back; bad options refused.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "boolean/boolean.hpp"
#include "brep/primitives.hpp"
#include "render/render.hpp"

namespace brep::render {
namespace {

Model single(Solid s) {
  Model m;
  m.solids.push_back(std::move(s));
  return m;
}

// A front view, one sample per pixel: every pixel's colour is one ray's.
RenderOptions front_view(int width, int height, bool lines) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.samples = 1;
  o.lines = lines;
  o.view = view_direction("front");
  return o;
}

bool background(const Image& image, int x, int y) {
  const std::uint8_t* p = image.at(x, y);
  return p[0] > 240 && p[1] > 240 && p[2] > 240;
}

// Pixel coordinates (centre of pixel) of a world point seen by an orthographic camera.
geom::Vec2 project(const Camera& c, const geom::Vec3& p, const RenderOptions& o) {
  const geom::Vec3 d = p - c.eye;
  const double x = (d.dot(c.right) / c.half_width + 1.0) * 0.5 * o.width;
  const double y = (1.0 - d.dot(c.up) / c.half_height) * 0.5 * o.height;
  return {x, y};
}

TEST(Render, ASphereSeenHeadOnCoversItsDisk) {
  const Model model = single(make_sphere(1.0, Placement{{0.3, -0.2, 0.5}}));
  const RenderOptions o = front_view(400, 300, false);
  const Image image = render(model, o);
  const Camera c = camera_for(model, o);
  const double pixel = 2.0 * c.half_width / o.width;
  long covered = 0;
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) covered += background(image, x, y) ? 0 : 1;
  }
  const double disk = std::numbers::pi / (pixel * pixel);
  EXPECT_NEAR(covered / disk, 1.0, 0.01) << covered << " pixels against " << disk;
  // And it is where the centre projects.
  const geom::Vec2 centre = project(c, geom::Vec3(0.3, -0.2, 0.5), o);
  EXPECT_FALSE(background(image, static_cast<int>(centre.x()), static_cast<int>(centre.y())));
}

TEST(Render, ABoxSeenFaceOnIsARectangleWithItsEdges) {
  const Model model = single(make_box({2, 1, 3}));
  const RenderOptions o = front_view(320, 240, true);
  const Image image = render(model, o);
  const Camera c = camera_for(model, o);
  const geom::Vec2 lo = project(c, geom::Vec3(0, 0, 3), o), hi = project(c, geom::Vec3(2, 0, 0), o);
  // Every pixel whose centre is a pixel inside the rectangle is the box, every one a pixel
  // outside is background; the edge rows and columns are dark lines.
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const bool inside = px > lo.x() + 1 && px < hi.x() - 1 && py > lo.y() + 1 && py < hi.y() - 1;
      const bool outside = px < lo.x() - 1 || px > hi.x() + 1 || py < lo.y() - 1 || py > hi.y() + 1;
      if (inside) {
        ASSERT_FALSE(background(image, x, y)) << x << "," << y;
      }
      if (outside) {
        ASSERT_TRUE(background(image, x, y)) << x << "," << y;
      }
    }
  }
  const int mid_y = static_cast<int>(0.5 * (lo.y() + hi.y()));
  const int left = static_cast<int>(std::floor(lo.x() + 0.5));
  int darkest = 255;
  for (int x = left - 1; x <= left + 1; ++x) darkest = std::min<int>(darkest, image.at(x, mid_y)[0]);
  const int face = image.at(static_cast<int>(0.5 * (lo.x() + hi.x())), mid_y)[0];
  EXPECT_LT(darkest, face - 60) << "no silhouette line at the box's left edge";
}

TEST(Render, ADrilledBoxShowsTheHoleWhereTheGeometryPutsIt) {
  const Solid box = make_box({2, 2, 2});
  // A drill along y, through the middle of the front face: seen from the front, a round hole.
  const Solid drill = make_cylinder(0.5, 4.0, Placement{{1, -1, 1}, {0, 1, 0}, {1, 0, 0}});
  const Model model = boolean::combine(boolean::Operation::kDifference, box, drill);
  ASSERT_EQ(model.solids.size(), 1u);
  const RenderOptions o = front_view(300, 300, false);
  const Image image = render(model, o);
  const Camera c = camera_for(model, o);
  const double pixel = 2.0 * c.half_width / o.width;
  const geom::Vec2 centre = project(c, geom::Vec3(1, 0, 1), o);
  const int y = static_cast<int>(centre.y());
  for (int x = 0; x < o.width; ++x) {
    const double from_axis = std::abs(x + 0.5 - centre.x()) * pixel;
    const double from_box = std::max(0.0, std::abs(x + 0.5 - centre.x()) * pixel - 1.0);
    if (from_axis < 0.5 - 1.5 * pixel) {
      EXPECT_TRUE(background(image, x, y)) << "hole at " << x;
    }
    if (from_axis > 0.5 + 1.5 * pixel && from_box <= 0.0 && from_axis < 1.0 - 1.5 * pixel) {
      EXPECT_FALSE(background(image, x, y)) << "box face at " << x;
    }
  }
}

TEST(Render, PicturesAreTheSameBytesWhateverTheThreads) {
  const Model model = boolean::combine(boolean::Operation::kDifference, make_box({2, 2, 2}),
                                       make_sphere(0.8, Placement{{1, 1, 2}}));
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.threads = 1;
  const Image one = render(model, o);
  o.threads = 0;
  const Image all = render(model, o);
  EXPECT_EQ(one.rgb, all.rgb);
  const auto dir = std::filesystem::temp_directory_path();
  const std::string a = (dir / "brep_render_a.png").string(), b = (dir / "brep_render_b.png").string();
  write_png(a, one);
  write_png(b, all);
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(a), bytes(b));
  const Image back = read_png(a);
  EXPECT_EQ(back.width, one.width);
  EXPECT_EQ(back.rgb, one.rgb);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(Render, ZebraStripesAlternateOnASphere) {
  RenderOptions o;
  o.width = 200;
  o.height = 200;
  o.zebra = true;
  o.samples = 1;
  const Image image = render(single(make_sphere(1.0)), o);
  int dark = 0, light = 0;
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      const int g = image.at(x, y)[0];
      if (g < 90) ++dark;
      if (g > 200 && !background(image, x, y)) ++light;
    }
  }
  EXPECT_GT(dark, 2000);
  EXPECT_GT(light, 2000);
}

TEST(Render, BadOptionsAreRefused) {
  const Model model = single(make_sphere(1.0));
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(render(model, o), Error);
  o.width = 100;
  o.samples = 3;
  EXPECT_THROW(render(model, o), Error);
  EXPECT_THROW(view_direction("sideways"), Error);
  EXPECT_THROW(view_direction("0,0,0"), Error);
  EXPECT_NEAR(view_direction("1,2,2").norm(), 1.0, 1e-15);
  EXPECT_THROW(read_png("/no/such/file.png"), Error);
}

}  // namespace
}  // namespace brep::render
