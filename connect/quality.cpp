#include "connect/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"

#include "connect/blend_optimization.hpp"
#include "geom/closest_point.hpp"

namespace brep::connect {

namespace {

using geom::Vec2;
using geom::Vec3;

// The angle between two lines (normals either way round). atan2 of the cross and dot
// products, not acos of the cosine: acos cannot tell angles below 2e-8 rad (1.2e-6 degrees).
double angle_degrees(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b))) * 180.0 / std::numbers::pi;
}

Vec3 normal_of(const geom::NurbsSurface& s, double u, double v) {
  const geom::SurfaceD1 d = s.evaluate_d1(u, v);
  return d.du.cross(d.dv);
}

}  // namespace

std::vector<double> BlendSamples::local_parameters(int samples) {
  if (samples < 1) throw Error(ErrorCode::kInvalidArgument, fmt::format("blend samples: {} samples per blend", samples));
  std::vector<double> local;
  for (int h = 0; h < kBlendsPerSegment; ++h) {
    for (int k = 0; k < samples; ++k) local.push_back((h + static_cast<double>(k) / samples) / kBlendsPerSegment);
  }
  return local;
}

BlendSamples::BlendSamples(const CurveOnBase& curve, int segments, int samples)
    : samples_(samples), domain_(domain_samples(curve, segments, local_parameters(samples))) {}

ConnectionQuality measure_connection(const BlendNet& net, const ConnectionCurves& curves,
                                     const std::array<geom::NurbsSurface, 2>& bases, const EnergyWeights& weights,
                                     int samples) {
  // Each blend measured on its own (in parallel), then summed in order: the figures do not
  // depend on the threads.
  struct Blend {
    double g0_max = 0.0, sum2 = 0.0, g1_max = 0.0, c1 = 0.0, g1_inside = 0.0;
  };
  if (net.pieces() != kBlendsPerSegment * curves.segments) {
    throw Error(ErrorCode::kInvalidArgument, fmt::format("connection quality: {} blends for curves of {} segments ({} a segment)",
                                                         net.pieces(), curves.segments, kBlendsPerSegment));
  }
  // Each blend as a surface once (the boundary measures take two neighbours each).
  std::vector<geom::NurbsSurface> pieces;
  pieces.reserve(static_cast<std::size_t>(net.pieces()));
  for (int i = 0; i < net.pieces(); ++i) pieces.push_back(net.piece(i));
  const std::array<BlendSamples, 2> domain{BlendSamples(curves.base[0], curves.segments, samples),
                                           BlendSamples(curves.base[1], curves.segments, samples)};
  auto domain_at = [&](int side, int i, int k) { return domain[static_cast<std::size_t>(side)].at(i, k); };
  std::vector<Blend> blends(static_cast<std::size_t>(net.pieces()));
  tbb::parallel_for(0, net.pieces(), [&](int i) {
    Blend& b = blends[static_cast<std::size_t>(i)];
    const geom::NurbsSurface& piece = pieces[static_cast<std::size_t>(i)];
    for (int k = 0; k < samples; ++k) {
      const double u = static_cast<double>(k) / samples;
      for (int side = 0; side < 2; ++side) {
        const Vec2 uv = domain_at(side, i, k);
        const geom::NurbsSurface& s = bases[static_cast<std::size_t>(side)];
        const geom::SurfaceD1 blend = piece.evaluate_d1(u, side);
        const geom::SurfacePointNormal base = s.point_and_normal(uv.x(), uv.y());
        const double gap = (blend.point - base.point).norm();
        b.g0_max = std::max(b.g0_max, gap);
        b.sum2 += gap * gap;
        b.g1_max = std::max(b.g1_max, angle_degrees(blend.du.cross(blend.dv), base.normal));
      }
    }
    // Across the boundary with the next blend.
    const geom::NurbsSurface& next = pieces[static_cast<std::size_t>((i + 1) % net.pieces())];
    for (int l = 0; l < net.rows(); ++l) {
      const Vec3 jump = (net.at(3 * i + 3, l) - net.at(3 * i + 2, l)) - (net.at(3 * i + 4, l) - net.at(3 * i + 3, l));
      b.c1 = std::max(b.c1, jump.norm());
    }
    for (int k = 1; k < samples; ++k) {
      const double v = static_cast<double>(k) / samples;
      b.g1_inside = std::max(b.g1_inside, angle_degrees(normal_of(piece, 1.0, v), normal_of(next, 0.0, v)));
    }
  });
  ConnectionQuality q;
  double sum2 = 0.0;
  for (const Blend& b : blends) {
    q.g0_max = std::max(q.g0_max, b.g0_max);
    sum2 += b.sum2;
    q.g1_max_degrees = std::max(q.g1_max_degrees, b.g1_max);
    q.interior_c1 = std::max(q.interior_c1, b.c1);
    q.interior_g1_degrees = std::max(q.interior_g1_degrees, b.g1_inside);
  }
  // The G1 constraint points: the blends' first columns, t = i / 3, each blend's first sample
  // (g1_constraint_parameters, blend_optimization.hpp).
  for (int i = 0; i < net.pieces(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const Vec2 uv = domain_at(side, i, 0);
      const double angle = angle_degrees(normal_of(pieces[static_cast<std::size_t>(i)], 0.0, side),
                                         bases[static_cast<std::size_t>(side)].normal(uv.x(), uv.y()));
      q.g1_constraint_degrees = std::max(q.g1_constraint_degrees, angle);
    }
  }
  q.g0_rms = std::sqrt(sum2 / std::max(2 * samples * net.pieces(), 1));
  q.energy = shape_energy(net, weights);
  return q;
}

Contact measure_contact(const std::vector<geom::NurbsSurface>& pieces, const ConnectionCurves& curves,
                        const std::array<geom::NurbsSurface, 2>& bases, int samples) {
  Contact c;
  double sum2 = 0.0;
  int count = 0;
  std::vector<double> angles;
  for (int i = 0; i < curves.segments; ++i) {
    const bool per_segment = static_cast<int>(pieces.size()) == curves.segments;
    for (int k = 0; k < samples; ++k) {
      const double t = i + static_cast<double>(k) / samples;
      for (int side = 0; side < 2; ++side) {
        const CurveOnBase& curve = curves.base[static_cast<std::size_t>(side)];
        // The point of the base surface the curve runs over, so that the gap counts how closely
        // the base holds the curve too.
        const Vec2 uv = curve.domain_curve.evaluate(t);
        const Vec3 p = bases[static_cast<std::size_t>(side)].evaluate(uv.x(), uv.y());
        // The nearest of the candidate surfaces.
        geom::SurfaceProjection q;
        const geom::NurbsSurface* s = nullptr;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
          if (per_segment && j != static_cast<std::size_t>(i)) continue;
          const geom::SurfaceProjection here = geom::closest_point(pieces[j], p);
          if (s == nullptr || here.distance < q.distance) {
            q = here;
            s = &pieces[j];
          }
        }
        c.g0_max = std::max(c.g0_max, q.distance);
        sum2 += q.distance * q.distance;
        ++count;
        angles.push_back(angle_degrees(s->normal(q.u, q.v), bases[static_cast<std::size_t>(side)].normal(uv.x(), uv.y())));
        c.g1_max_degrees = std::max(c.g1_max_degrees, angles.back());
      }
    }
  }
  c.g0_rms = std::sqrt(sum2 / std::max(count, 1));
  if (!angles.empty()) {
    std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2), angles.end());
    c.g1_median_degrees = angles[angles.size() / 2];
  }
  return c;
}

}  // namespace brep::connect
