#include "render/render.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"
#include "geom/bounds.hpp"
#include "geom/closest_point.hpp"
#include "render/ray_scene.hpp"

namespace brep::render {

namespace {

using geom::Vec3;

constexpr int kMaxSize = 16384;
constexpr int kMaxSamples = 64;
const Vec3 kBackground(0.96, 0.96, 0.97);
const Vec3 kDefaultColor(0.60, 0.68, 0.80);
const Vec3 kLineColor(0.12, 0.12, 0.14);
// Leaves stray at most this fraction of a pixel from the surface: their error never shows.
constexpr double kFlatnessInPixels = 0.25;

struct Sample {
  Vec3 color = kBackground;
  int face = -1;
  double depth = 0.0;
};

Vec3 to_vec(const std::array<std::uint8_t, 3>& c) { return Vec3(c[0], c[1], c[2]) / 255.0; }

class Shader {
 public:
  Shader(const Camera& camera, const RenderOptions& options) : camera_(camera), options_(options) {
    key_ = (-camera.forward + 0.8 * camera.up - 0.6 * camera.right).normalized();
    fill_ = (-camera.forward - 0.3 * camera.up + 0.8 * camera.right).normalized();
  }

  Vec3 shade(const pmc::Ray& ray, const SceneHit& hit) const {
    const Vec3 view = -ray.direction;
    Vec3 n = hit.normal;
    if (n.dot(view) < 0.0) n = -n;  // the inside of a hole, the back of an open shell
    if (options_.zebra) {
      const Vec3 r = ray.direction - 2.0 * ray.direction.dot(n) * n;
      const double elevation = std::asin(std::clamp(r.dot(camera_.up), -1.0, 1.0));
      const long band = static_cast<long>(std::floor((elevation / std::numbers::pi + 0.5) * 2.0 * options_.zebra_stripes));
      const double tone = band % 2 == 0 ? 0.06 : 0.8;  // light stripes stay apart from the background
      return Vec3::Constant(tone * (0.85 + 0.15 * n.dot(view)));
    }
    Vec3 base = kDefaultColor;
    if (hit.face >= 0 && hit.face < static_cast<int>(options_.face_colors.size())) {
      base = to_vec(options_.face_colors[static_cast<std::size_t>(hit.face)]);
    }
    const double diffuse = 0.18 + 0.72 * std::max(0.0, n.dot(key_)) + 0.28 * std::max(0.0, n.dot(fill_));
    const Vec3 reflected = 2.0 * n.dot(key_) * n - key_;
    const double specular = n.dot(key_) > 0.0 ? 0.35 * std::pow(std::max(0.0, reflected.dot(view)), 40.0) : 0.0;
    return (base * diffuse + Vec3::Constant(specular)).cwiseMin(Vec3::Ones());
  }

 private:
  const Camera& camera_;
  const RenderOptions& options_;
  Vec3 key_, fill_;
};

std::uint8_t to_byte(double linear) {
  // A display gamma, so that shading reads as it would on screen.
  const double g = std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / 2.2);
  return static_cast<std::uint8_t>(std::lround(255.0 * g));
}

template <typename F>
void rows_in_parallel(int rows, int threads, const F& f) {
  const auto run = [&](const tbb::blocked_range<int>& r) {
    for (int y = r.begin(); y < r.end(); ++y) f(y);
  };
  if (threads == 1) {
    run(tbb::blocked_range<int>(0, rows));
    return;
  }
  std::optional<tbb::global_control> limit;
  if (threads > 1) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::parallel_for(tbb::blocked_range<int>(0, rows, 4), run);
}

geom::Box3 model_box(const Model& model) {
  geom::Box3 box;
  for (const std::vector<Solid>* group : {&model.solids, &model.open_shells}) {
    for (const Solid& s : *group) {
      for (const TrimmedPatch& p : s.patches()) box.extend(geom::tight_box(p.surface));
    }
  }
  return box;
}

}  // namespace

Camera camera_for(const Model& model, const RenderOptions& options) {
  const double aspect = static_cast<double>(options.width) / options.height;
  const geom::Box3 box = model_box(model);
  // A coarse scene knows which pieces the trims keep: a Boolean result's surfaces reach far
  // beyond what is left of them.
  const RayScene coarse(model, 1e-2 * std::max(box.diagonal(), 1e-300));
  return frame(coarse.bounds().is_empty() ? box : coarse.bounds(), options.view, options.projection, aspect);
}

Image render(const Model& model, const RenderOptions& options, RenderStats* stats) {
  if (options.width < 1 || options.height < 1 || options.width > kMaxSize || options.height > kMaxSize) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("image size {}x{} is not within 1x1 and {}x{}", options.width, options.height, kMaxSize, kMaxSize));
  }
  const int k = static_cast<int>(std::lround(std::sqrt(std::max(1, options.samples))));
  if (k * k != options.samples || options.samples > kMaxSamples) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("{} samples per pixel: must be a square (1, 4, 9, 16, ...) up to {}", options.samples, kMaxSamples));
  }
  if (!options.view.allFinite() || !(options.view.norm() > 0.0)) throw Error(ErrorCode::kInvalidArgument, "the view direction is zero");

  const auto start = std::chrono::steady_clock::now();
  const Camera camera = camera_for(model, options);
  const geom::Box3 box = model_box(model);
  const double distance = box.is_empty() ? 1.0 : (box.center() - camera.eye).norm();
  const RayScene scene(model, kFlatnessInPixels * camera.pixel_size(options.width, distance));
  const auto traced = std::chrono::steady_clock::now();

  const int sw = options.width * k, sh = options.height * k;
  std::vector<Sample> samples(static_cast<std::size_t>(sw) * static_cast<std::size_t>(sh));
  const Shader shader(camera, options);
  rows_in_parallel(sh, options.threads, [&](int y) {
    for (int x = 0; x < sw; ++x) {
      const pmc::Ray ray = camera.ray((x + 0.5) / sw, (y + 0.5) / sh);
      Sample& s = samples[static_cast<std::size_t>(y) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x)];
      if (const auto hit = scene.nearest(ray)) s = {shader.shade(ray, *hit), hit->face, hit->t};
    }
  });

  // Lines where a neighbouring sample shows another face, the background, or a far surface
  // (a silhouette of a face over itself), about a pixel wide whatever the samples.
  std::vector<char> line(samples.size(), 0);
  if (options.lines && !options.zebra) {
    const int reach = std::max(1, k / 2);
    const double jump = 8.0 * camera.pixel_size(sw, distance);
    rows_in_parallel(sh, options.threads, [&](int y) {
      for (int x = 0; x < sw; ++x) {
        const Sample& s = samples[static_cast<std::size_t>(y) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x)];
        bool edge = false;
        for (int d = 1; d <= reach && !edge; ++d) {
          for (const auto [dx, dy] : {std::array<int, 2>{d, 0}, {-d, 0}, {0, d}, {0, -d}}) {
            const int a = x + dx, b = y + dy;
            if (a < 0 || b < 0 || a >= sw || b >= sh) continue;
            const Sample& o = samples[static_cast<std::size_t>(b) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(a)];
            // On the model's side of a silhouette, on both sides of an edge between faces.
            if (s.face >= 0 && (o.face != s.face || std::abs(o.depth - s.depth) > jump)) {
              edge = true;
              break;
            }
          }
        }
        line[static_cast<std::size_t>(y) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x)] = edge;
      }
    });
  }

  Image image(options.width, options.height);
  rows_in_parallel(options.height, options.threads, [&](int y) {
    for (int x = 0; x < options.width; ++x) {
      Vec3 sum = Vec3::Zero();
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
          const std::size_t index = static_cast<std::size_t>(y * k + j) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x * k + i);
          sum += line[index] ? kLineColor : samples[index].color;
        }
      }
      const Vec3 c = sum / (k * k);
      std::uint8_t* p = image.at(x, y);
      p[0] = to_byte(c.x());
      p[1] = to_byte(c.y());
      p[2] = to_byte(c.z());
    }
  });
  if (stats) {
    const auto done = std::chrono::steady_clock::now();
    stats->rays = static_cast<long>(sw) * sh;
    stats->seconds = std::chrono::duration<double>(done - traced).count();
    stats->scene_seconds = std::chrono::duration<double>(traced - start).count();
    stats->leaves = scene.leaf_count();
  }
  return image;
}

std::vector<std::array<std::uint8_t, 3>> colors_by_source(const Model& result, const Model& first,
                                                          std::array<std::uint8_t, 3> a, std::array<std::uint8_t, 3> b) {
  std::vector<const geom::NurbsSurface*> mine;
  for (const Solid& s : first.solids) {
    for (const TrimmedPatch& p : s.patches()) mine.push_back(&p.surface);
  }
  // The same surface, whatever its representation after a round trip through a file: points
  // of the result's surface lie on the operand's.
  auto same = [](const geom::NurbsSurface& x, const geom::NurbsSurface& y) {
    const double size = std::max(geom::tight_box(y).diagonal(), 1e-300);
    for (double fu : {0.25, 0.5, 0.75}) {
      for (double fv : {0.25, 0.5, 0.75}) {
        const Vec3 p = x.evaluate(x.first_u() + fu * (x.last_u() - x.first_u()), x.first_v() + fv * (x.last_v() - x.first_v()));
        if (geom::closest_point(y, p).distance > 1e-7 * size) return false;
      }
    }
    return true;
  };
  std::vector<std::array<std::uint8_t, 3>> out;
  for (const std::vector<Solid>* group : {&result.solids, &result.open_shells}) {
    for (const Solid& s : *group) {
      for (const TrimmedPatch& p : s.patches()) {
        const bool from_first = std::any_of(mine.begin(), mine.end(), [&](const geom::NurbsSurface* m) { return same(*m, p.surface); });
        out.push_back(from_first ? a : b);
      }
    }
  }
  return out;
}

}  // namespace brep::render
