#include "brep/primitives.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "base/error.hpp"
#include "brep/mass_properties.hpp"
#include "geom/bounds.hpp"
#include "geom/circle.hpp"
#include "geom/clamping.hpp"
#include "geom/line_segment.hpp"
#include "geom/revolution.hpp"

namespace brep {

using geom::Vec2;
using geom::Vec3;
using geom::Vec4;

namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;

struct Frame {
  Vec3 o, x, y, z;
  Vec3 at(double a, double b, double c) const { return o + a * x + b * y + c * z; }
};

Frame frame_of(const Placement& at) {
  const double axis_length = at.axis.norm();
  if (!(axis_length > 0.0) || !at.axis.allFinite() || !at.origin.allFinite()) {
    throw Error(ErrorCode::kInvalidArgument, "placement: the axis is zero or not finite");
  }
  const Vec3 z = at.axis / axis_length;
  const Vec3 x_raw = at.ref_direction - at.ref_direction.dot(z) * z;
  if (!(x_raw.norm() > 1e-12 * std::max(1.0, at.ref_direction.norm()))) {
    throw Error(ErrorCode::kInvalidArgument, "placement: the reference direction is parallel to the axis");
  }
  const Vec3 x = x_raw.normalized();
  return {at.origin, x, z.cross(x), z};
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("{} must be positive and finite, got {}", what, value));
  }
}

// The loop around the whole parameter rectangle, counter-clockwise.
TrimLoop rectangle_loop(const geom::NurbsSurface& s) {
  const double u0 = s.first_u(), u1 = s.last_u(), v0 = s.first_v(), v1 = s.last_v();
  std::vector<TrimSegment> segments;
  segments.push_back({geom::line_segment<2>(Vec2(u0, v0), Vec2(u1, v0), u0, u1), {}});
  segments.push_back({geom::line_segment<2>(Vec2(u1, v0), Vec2(u1, v1), v0, v1), {}});
  segments.push_back({geom::line_segment<2>(Vec2(u1, v1), Vec2(u0, v1), u0, u1), {}});
  segments.push_back({geom::line_segment<2>(Vec2(u0, v1), Vec2(u0, v0), v0, v1), {}});
  return TrimLoop(std::move(segments));
}

TrimmedPatch patch_from_loops(geom::NurbsSurface surface, std::vector<TrimLoop> loops, const Tolerance& tol) {
  const double uv_tol = parametric_tolerance(surface, tol.linear);
  CsgTree2D region = CsgTree2D::from_handedness(std::move(loops), uv_tol);
  return {std::move(surface), std::move(region), false};
}

TrimmedPatch full_patch(geom::NurbsSurface surface, const Tolerance& tol) {
  TrimLoop loop = rectangle_loop(surface);
  return patch_from_loops(std::move(surface), {std::move(loop)}, tol);
}

// The plane o + u a + v b over [u0, u1] x [v0, v1] (a, b orthonormal): uv are lengths.
geom::NurbsSurface plane(const Vec3& o, const Vec3& a, const Vec3& b, double u0, double u1, double v0, double v1) {
  const std::vector<Vec3> net{o + u0 * a + v0 * b, o + u0 * a + v1 * b, o + u1 * a + v0 * b, o + u1 * a + v1 * b};
  return geom::NurbsSurface(1, 1, {u0, u0, u1, u1}, {v0, v0, v1, v1}, 2, 2, net);
}

// Links the patches and turns every patch over if the whole came out inside-out (the signed
// volume tells), so builders need not predict the orientation of profiles they are given.
Solid finish(std::vector<TrimmedPatch> patches, const Tolerance& tol) {
  Solid solid = link_by_geometry(std::move(patches), tol.linear);
  if (mass_properties(solid).volume >= 0.0) return solid;
  std::vector<TrimmedPatch> flipped = solid.patches();
  for (TrimmedPatch& p : flipped) p.reversed = !p.reversed;
  return link_by_geometry(std::move(flipped), tol.linear);
}

// A closed (or open, axis-to-axis) profile turned a full turn about the frame's z axis.
std::vector<TrimmedPatch> revolved_patches(const geom::NurbsCurve3& profile, const Frame& f, const Tolerance& tol) {
  return {full_patch(geom::revolve(profile, f.o, f.z, kTurn), tol)};
}

}  // namespace

Solid make_box(const Vec3& size, const Placement& at, const Tolerance& tol) {
  require_positive(size.x(), "box size x");
  require_positive(size.y(), "box size y");
  require_positive(size.z(), "box size z");
  const Frame f = frame_of(at);
  const double sx = size.x(), sy = size.y(), sz = size.z();
  // Each face: corner, then directions a, b with a x b the outward normal.
  std::vector<TrimmedPatch> faces;
  faces.push_back(full_patch(plane(f.o, f.y, f.x, 0, sy, 0, sx), tol));                     // z = 0
  faces.push_back(full_patch(plane(f.at(0, 0, sz), f.x, f.y, 0, sx, 0, sy), tol));          // z = sz
  faces.push_back(full_patch(plane(f.o, f.x, f.z, 0, sx, 0, sz), tol));                     // y = 0
  faces.push_back(full_patch(plane(f.at(0, sy, 0), f.z, f.x, 0, sz, 0, sx), tol));          // y = sy
  faces.push_back(full_patch(plane(f.o, f.z, f.y, 0, sz, 0, sy), tol));                     // x = 0
  faces.push_back(full_patch(plane(f.at(sx, 0, 0), f.y, f.z, 0, sy, 0, sz), tol));          // x = sx
  return finish(std::move(faces), tol);
}

Solid make_sphere(double radius, const Placement& at, const Tolerance& tol) {
  require_positive(radius, "sphere radius");
  const Frame f = frame_of(at);
  std::vector<TrimmedPatch> patches;
  patches.push_back(full_patch(geom::sphere_surface(f.o, radius, f.z, f.x), tol));
  return finish(std::move(patches), tol);
}

namespace {

// A planar disk cap of radius r centred at c whose boundary starts at c + r x and whose
// outward normal is n = a x b; the trim circle starts at the point of the lateral surface's
// seam so that the edges link.
TrimmedPatch disk(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& x, double r, const Tolerance& tol) {
  // The plane reaches past the rim: a circle a hair wider (the cap of a coaxial cylinder a
  // tenth of a tolerance larger) stays inside its domain instead of grazing the square's edges,
  // where the intersection would leave the domain for a short arc and the cut fall apart.
  constexpr double kPlaneMargin = 1.25;
  const double h = kPlaneMargin * r;
  geom::NurbsSurface s = plane(c, a, b, -h, h, -h, h);
  // uv of the point c + r x: (r x.a, r x.b); start the circle at that angle.
  const double start = std::atan2(x.dot(b), x.dot(a));
  std::vector<TrimSegment> segments;
  segments.push_back({geom::circle_arc<2>(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), r, start, start + kTurn), {}});
  return patch_from_loops(std::move(s), {TrimLoop(std::move(segments))}, tol);
}

}  // namespace

Solid make_cone(double r0, double r1, double height, const Placement& at, const Tolerance& tol) {
  require_positive(height, "cone height");
  if (!(r0 >= 0.0) || !(r1 >= 0.0) || !std::isfinite(r0) || !std::isfinite(r1) || !(r0 > 0.0 || r1 > 0.0)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("cone radii must be finite, non-negative and not both zero, got {} and {}", r0, r1));
  }
  const Frame f = frame_of(at);
  std::vector<TrimmedPatch> patches =
      revolved_patches(geom::line_segment<3>(f.at(r0, 0, 0), f.at(r1, 0, height), 0.0, height), f, tol);
  if (r0 > 0.0) patches.push_back(disk(f.o, f.y, f.x, f.x, r0, tol));
  if (r1 > 0.0) patches.push_back(disk(f.at(0, 0, height), f.x, f.y, f.x, r1, tol));
  return finish(std::move(patches), tol);
}

Solid make_cylinder(double radius, double height, const Placement& at, const Tolerance& tol) {
  require_positive(radius, "cylinder radius");
  require_positive(height, "cylinder height");
  return make_cone(radius, radius, height, at, tol);
}

Solid make_torus(double major, double minor, const Placement& at, const Tolerance& tol) {
  require_positive(major, "torus major radius");
  require_positive(minor, "torus minor radius");
  if (!(minor < major)) {
    throw Error(ErrorCode::kInvalidArgument,
                fmt::format("torus minor radius {} must be smaller than the major radius {}", minor, major));
  }
  const Frame f = frame_of(at);
  const geom::NurbsCurve3 tube = geom::circle<3>(f.at(major, 0, 0), f.x, f.z, minor);
  return finish(revolved_patches(tube, f, tol), tol);
}

Solid make_revolution(const geom::NurbsCurve3& profile, const Placement& at, const Tolerance& tol) {
  const Frame f = frame_of(at);
  // The profile is given in local coordinates: map its control points into the frame.
  std::vector<Vec4> points;
  for (const Vec4& h : profile.homogeneous_points()) {
    const Vec3 p = h.head<3>() / h[3];
    if (p.x() < -tol.linear || std::abs(p.y()) > tol.linear) {
      throw Error(ErrorCode::kInvalidArgument,
                  "revolution: the profile must lie in the local xz half-plane x >= 0 (a control point does not)");
    }
    const Vec3 q = f.at(p.x(), 0.0, p.z());
    points.emplace_back(h[3] * q.x(), h[3] * q.y(), h[3] * q.z(), h[3]);
  }
  const geom::NurbsCurve3 placed = geom::NurbsCurve3::from_homogeneous(profile.degree(), profile.knots(), points);
  const Vec3 a = placed.evaluate(placed.first_param());
  const Vec3 b = placed.evaluate(placed.last_param());
  const auto off_axis = [&](const Vec3& p) { return ((p - f.o) - (p - f.o).dot(f.z) * f.z).norm(); };
  const bool closed = (a - b).norm() <= tol.linear;
  if (!closed && (off_axis(a) > tol.linear || off_axis(b) > tol.linear)) {
    throw Error(ErrorCode::kInvalidArgument,
                "revolution: an open profile must start and end on the axis (else the solid would not be closed)");
  }
  return finish(revolved_patches(placed, f, tol), tol);
}

Solid make_prism(const std::vector<geom::NurbsCurve2>& profile, double height, const Placement& at,
                 const Tolerance& tol) {
  require_positive(height, "prism height");
  if (profile.empty()) throw Error(ErrorCode::kInvalidArgument, "prism: the profile has no curves");
  const Frame f = frame_of(at);
  std::vector<TrimSegment> loop_segments;
  geom::Box2 box;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const auto& c = profile[k];
    const auto& next = profile[(k + 1) % profile.size()];
    if ((c.evaluate(c.last_param()) - next.evaluate(next.first_param())).norm() > tol.linear) {
      throw Error(ErrorCode::kInvalidArgument,
                  fmt::format("prism: profile curve {} does not end where curve {} starts", k, (k + 1) % profile.size()));
    }
    loop_segments.push_back({c, {}});
    box.extend(geom::control_box(c));
  }
  TrimLoop loop(std::move(loop_segments));
  if (!loop.counter_clockwise()) loop = loop.reversed();
  std::vector<TrimmedPatch> patches;
  // Walls: each profile curve swept along z, u along the curve, v up.
  for (const TrimSegment& seg : loop.segments()) {
    const auto& c = seg.curve;
    std::vector<Vec4> net;
    for (const auto& h : c.homogeneous_points()) {
      for (double z : {0.0, height}) {
        const Vec3 q = f.at(h.x() / h.z(), h.y() / h.z(), z);
        net.emplace_back(h.z() * q.x(), h.z() * q.y(), h.z() * q.z(), h.z());
      }
    }
    patches.push_back(full_patch(
        geom::NurbsSurface::from_homogeneous(c.degree(), 1, c.knots(), {0, 0, height, height}, c.size(), 2, net), tol));
  }
  // Caps over the profile's box: uv are the local xy coordinates; the bottom one is the same
  // plane turned over (the orientation flag), so both keep the profile loop as it is.
  const double x0 = box.min.x(), x1 = box.max.x(), y0 = box.min.y(), y1 = box.max.y();
  TrimmedPatch bottom = patch_from_loops(plane(f.o, f.x, f.y, x0, x1, y0, y1), {loop}, tol);
  bottom.reversed = true;
  patches.push_back(std::move(bottom));
  patches.push_back(patch_from_loops(plane(f.at(0, 0, height), f.x, f.y, x0, x1, y0, y1), {loop}, tol));
  return finish(std::move(patches), tol);
}

Solid make_blob(double radius, double roughness, std::uint64_t seed, const Placement& at, const Tolerance& tol) {
  require_positive(radius, "blob radius");
  if (!(roughness >= 0.0 && roughness < 0.5)) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("blob roughness must be in [0, 0.5), got {}", roughness));
  }
  const Frame f = frame_of(at);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr int kAround = 9;  // poles around the axis (periodic)
  constexpr int kAlong = 8;   // rows from pole to pole, the first and last pinched to a point
  constexpr int kDegree = 3;
  // Non-uniform knots in both directions.
  std::vector<double> around{0.0};
  for (int i = 0; i < kAround; ++i) around.push_back(around.back() + 0.7 + 0.6 * unit(rng));
  std::vector<double> along(kDegree + 1, 0.0);
  double t = 0.0;
  for (int j = 0; j < kAlong - kDegree - 1; ++j) along.push_back(t += 0.7 + 0.6 * unit(rng));
  along.insert(along.end(), kDegree + 1, t + 0.7 + 0.6 * unit(rng));
  std::vector<Vec4> net;
  for (int i = 0; i < kAround; ++i) {
    const double theta = kTurn * (i + 0.3 * (unit(rng) - 0.5)) / kAround;
    for (int j = 0; j < kAlong; ++j) {
      const double phi = std::numbers::pi * j / (kAlong - 1);  // 0 at the south pole
      const double r = (j == 0 || j == kAlong - 1) ? radius : radius * (1.0 + roughness * (2.0 * unit(rng) - 1.0));
      const Vec3 p = f.at(r * std::sin(phi) * std::cos(theta), r * std::sin(phi) * std::sin(theta), -r * std::cos(phi));
      net.emplace_back(p.x(), p.y(), p.z(), 1.0);
    }
  }
  const geom::NurbsSurface s =
      geom::clamped_surface({kDegree, around, true}, {kDegree, along, false}, kAround, kAlong, std::move(net));
  std::vector<TrimmedPatch> patches;
  patches.push_back(full_patch(s, tol));
  return finish(std::move(patches), tol);
}

}  // namespace brep
