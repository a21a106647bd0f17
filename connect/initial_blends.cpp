#include "connect/initial_blends.hpp"

#include <cmath>
#include <vector>

#include <Eigen/LU>
#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "base/error.hpp"

#include "geom/knot_insertion.hpp"
#include "geom/splitting.hpp"

namespace brep::connect {

namespace {

using geom::NurbsSurface;
using geom::Vec2;
using geom::Vec3;

using Patch = std::array<std::array<Vec3, 4>, 4>;  // [column along u][row across]

using Bezier = std::array<Vec3, 4>;

// The cubic Bezier pieces of the curve on [i, i + 1], i < segments: its own pieces, taken apart
// once, where its knots are those integers (extracting every piece from the whole curve would
// cost the whole curve each time); else each cut out.
std::vector<Bezier> unit_beziers(const geom::NurbsCurve3& c, int segments) {
  std::vector<Bezier> out;
  const std::vector<geom::BezierPolygon3> pieces = geom::bezier_polygons(c);
  bool on_units = c.degree() == 3 && static_cast<int>(pieces.size()) == segments;
  for (std::size_t i = 0; on_units && i < pieces.size(); ++i) {
    on_units = pieces[i].first == static_cast<double>(i) && pieces[i].last == static_cast<double>(i + 1);
  }
  for (int i = 0; i < segments; ++i) {
    if (on_units) {
      const geom::BezierPolygon3& b = pieces[static_cast<std::size_t>(i)];
      Bezier q;
      for (std::size_t k = 0; k < 4; ++k) q[k] = b.points[k].head<3>() / b.points[k][3];
      out.push_back(q);
      continue;
    }
    const geom::NurbsCurve3 b = geom::bezier_segments(geom::segment(c, i, i + 1)).front();
    out.push_back({b.control_point(0), b.control_point(1), b.control_point(2), b.control_point(3)});
  }
  return out;
}

// Segment patches into the net's pieces 3i, 3i + 1, 3i + 2: each 4 x 4 Bezier patch split into
// thirds along u and refined into spans_v spans across. Both are linear in the control points
// and act on each direction alone, the same for every segment: the weights of a cubic's points
// after the split (along) and after the refinement (across) are taken once from the unit
// cubics, and each segment is then two small sums of products (refined across, then split
// along), not a patch split and refined.
class SegmentToPieces {
 public:
  explicit SegmentToPieces(int spans_v)
      : rows_(3 + spans_v), along_(static_cast<std::size_t>(kBlendsPerSegment * 16)), across_(static_cast<std::size_t>(rows_ * 4)) {
    std::vector<double> knots_across;
    for (int s = 1; s < spans_v; ++s) knots_across.push_back(static_cast<double>(s) / spans_v);
    for (int k = 0; k < 4; ++k) {
      std::vector<Vec2> unit(4, Vec2::Zero());
      unit[static_cast<std::size_t>(k)] = Vec2(1, 0);
      const geom::NurbsCurve2 cubic(3, {0, 0, 0, 0, 1, 1, 1, 1}, unit);
      geom::NurbsCurve2 rest = cubic;
      for (int h = 0; h < kBlendsPerSegment; ++h) {
        geom::NurbsCurve2 piece = rest;
        if (h + 1 < kBlendsPerSegment) {
          auto [first, second] = geom::split(rest, static_cast<double>(h + 1) / kBlendsPerSegment);
          piece = std::move(first);
          rest = std::move(second);
        }
        for (int c = 0; c < 4; ++c) along_[static_cast<std::size_t>((h * 4 + c) * 4 + k)] = piece.control_point(c).x();
      }
      const geom::NurbsCurve2 refined = knots_across.empty() ? cubic : geom::refine_knots(cubic, knots_across);
      for (int l = 0; l < rows_; ++l) across_[static_cast<std::size_t>(l * 4 + k)] = refined.control_point(l).x();
    }
  }

  // Segment i's pieces into the net. Its first column is its predecessor's last: segment i
  // writes it for i > 0, the last segment (around the ring) for i = 0, so that every column has
  // one writer and segments can be stored in parallel.
  void store(BlendNet& net, int i, const Patch& q) const {
    const int segments = net.pieces() / kBlendsPerSegment;
    std::vector<Vec3> refined(static_cast<std::size_t>(4 * rows_));  // [column of q][row of the net]
    for (int cu = 0; cu < 4; ++cu) {
      for (int l = 0; l < rows_; ++l) {
        Vec3 p = Vec3::Zero();
        for (int cv = 0; cv < 4; ++cv) p += across_[static_cast<std::size_t>(l * 4 + cv)] * q[static_cast<std::size_t>(cu)][static_cast<std::size_t>(cv)];
        refined[static_cast<std::size_t>(cu * rows_ + l)] = p;
      }
    }
    for (int h = 0; h < kBlendsPerSegment; ++h) {
      for (int c = 0; c < 4; ++c) {
        if (h == 0 && c == 0 && i == 0 && segments > 1) continue;
        if (h == kBlendsPerSegment - 1 && c == 3 && i + 1 < segments) continue;
        const double* w = &along_[static_cast<std::size_t>((h * 4 + c) * 4)];
        for (int l = 0; l < rows_; ++l) {
          Vec3 p = Vec3::Zero();
          for (int cu = 0; cu < 4; ++cu) p += w[cu] * refined[static_cast<std::size_t>(cu * rows_ + l)];
          net.at(3 * (kBlendsPerSegment * i + h) + c, l) = p;
        }
      }
    }
  }

 private:
  int rows_;
  std::vector<double> along_;   // [piece][its column][the cubic's point]
  std::vector<double> across_;  // [row][the cubic's point]
};

// outward_derivative given the domain curve's point and derivative there.
Vec3 outward_derivative_at(const NurbsSurface& s, bool reversed, const Vec2& uv, const Vec2& d) {
  // In the domain scaled to the unit square, as the seed has it: the tension then means the
  // same whatever the parameter ranges.
  const double width = s.last_u() - s.first_u(), height = s.last_v() - s.first_v();
  const Vec2 tau = Vec2(d.x() / width, d.y() / height).normalized();
  // The trimmed region is left of the curve's direction, or right of it when reversed.
  const Vec2 out = reversed ? Vec2(-tau.y(), tau.x()) : Vec2(tau.y(), -tau.x());
  const geom::SurfaceD1 e = s.evaluate_d1(uv.x(), uv.y());
  return e.du * (width * out.x()) + e.dv * (height * out.y());
}

// outward_derivative at t = j / per_segment, j = 0 .. segments x per_segment: the domain curve
// sampled alike on every segment, the last point at the end of the last.
std::vector<Vec3> outward_derivatives(const NurbsSurface& s, const CurveOnBase& c, int segments, int per_segment) {
  std::vector<double> local;
  for (int k = 0; k <= per_segment; ++k) local.push_back(static_cast<double>(k) / per_segment);
  const geom::PieceSamples<2> domain = domain_samples(c, segments, std::move(local));
  std::vector<Vec3> out(static_cast<std::size_t>(segments * per_segment) + 1);
  for (std::size_t j = 0; j < out.size(); ++j) {
    const int piece = std::min(static_cast<int>(j) / per_segment, segments - 1);
    const int k = static_cast<int>(j) - piece * per_segment;
    out[j] = outward_derivative_at(s, c.reversed, domain.point(piece, k), domain.derivative(piece, k));
  }
  return out;
}

}  // namespace

Vec3 outward_derivative(const NurbsSurface& s, const CurveOnBase& c, double t) {
  Vec2 point_and_tangent[2];
  c.domain_curve.derivatives(t, 1, point_and_tangent);
  return outward_derivative_at(s, c.reversed, point_and_tangent[0], point_and_tangent[1]);
}

BlendNet initial_blends(const ConnectionCurves& curves, const std::array<NurbsSurface, 2>& bases,
                        const Tension& tension, int spans_v) {
  BlendNet net(kBlendsPerSegment * curves.segments, spans_v);
  const SegmentToPieces into_net(spans_v);
  const CurveOnBase& c0 = curves.base[0];
  const CurveOnBase& c1 = curves.base[1];
  const std::vector<Bezier> b0 = unit_beziers(c0.curve, curves.segments), b1 = unit_beziers(c1.curve, curves.segments);
  tbb::parallel_for(0, curves.segments, [&](int i) {
    const double mid = i + 0.5;
    const Vec3 v0 = outward_derivative(bases[0], c0, mid);
    const Vec3 v1 = outward_derivative(bases[1], c1, mid);
    const Vec3 e0 = c0.curve.evaluate(mid), e3 = c1.curve.evaluate(mid);
    const Vec3 e1 = e0 + tension.w1 / 3 * v0, e2 = e3 + tension.w2 / 3 * v1;
    const Vec3 offset1 = e1 - (2 * e0 + e3) / 3, offset2 = e2 - (e0 + 2 * e3) / 3;
    const double sin0 = std::abs(v0.normalized().dot(c0.normal)), sin1 = std::abs(v1.normalized().dot(c1.normal));
    const std::array<double, 4> alpha{0.0, tension.w1 * sin0, 1.0 - tension.w2 * sin1, 1.0};
    const std::array<Vec3, 4> offset{Vec3::Zero(), offset1, offset2, Vec3::Zero()};
    const Bezier& p0 = b0[static_cast<std::size_t>(i)];
    const Bezier& p1 = b1[static_cast<std::size_t>(i)];
    Patch q;
    for (std::size_t j = 0; j < 4; ++j) {
      for (std::size_t l = 0; l < 4; ++l) q[j][l] = (1 - alpha[l]) * p0[j] + alpha[l] * p1[j] + offset[l];
    }
    into_net.store(net, i, q);
  });
  return net;
}

std::array<Vec3, 4> cubic_through_thirds(const std::array<Vec3, 4>& values) {
  static const Eigen::Matrix4d to_bezier = [] {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      const double t = r / 3.0;
      m.row(r) << (1 - t) * (1 - t) * (1 - t), 3 * t * (1 - t) * (1 - t), 3 * t * t * (1 - t), t * t * t;
    }
    return Eigen::Matrix4d(m.inverse());
  }();
  std::array<Vec3, 4> out;
  for (int r = 0; r < 4; ++r) {
    out[static_cast<std::size_t>(r)] = Vec3::Zero();
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(r)] += to_bezier(r, c) * values[static_cast<std::size_t>(c)];
  }
  return out;
}

std::vector<Vec3> derivatives_at_thirds(const NurbsSurface& face, const CurveOnBase& curve, int segments) {
  return outward_derivatives(face, curve, segments, 3 * kBlendsPerSegment);
}

BlendThirds blend_thirds(const ConnectionCurves& curves, const std::array<NurbsSurface, 2>& bases) {
  BlendThirds out;
  tbb::parallel_for(0, 2, [&](int side) {
    const std::size_t k = static_cast<std::size_t>(side);
    out.derivatives[k] = derivatives_at_thirds(bases[k], curves.base[k], curves.segments);
  });
  return out;
}

void set_boundary_tangents(BlendNet& net, const BlendThirds& thirds, const Tension& tension) {
  const double across = 3.0 * net.spans_v();
  for (int side = 0; side < 2; ++side) {
    const std::vector<Vec3>& v = thirds.derivatives[static_cast<std::size_t>(side)];
    if (v.size() != static_cast<std::size_t>(3 * net.pieces()) + 1) {
      throw Error(ErrorCode::kInvalidArgument, fmt::format("boundary tangents: {} derivatives for {} blends", v.size(), net.pieces()));
    }
    const double sign = side == 0 ? tension.w1 : -tension.w2;
    const int edge = side == 0 ? 0 : net.rows() - 1, inner = side == 0 ? 1 : net.rows() - 2;
    for (int piece = 0; piece < net.pieces(); ++piece) {
      std::array<Vec3, 4> values;
      for (int r = 0; r < 4; ++r) values[static_cast<std::size_t>(r)] = sign * v[static_cast<std::size_t>(3 * piece + r)];
      const std::array<Vec3, 4> d = cubic_through_thirds(values);
      for (int c = 0; c < 4; ++c) {
        // Shared columns get the same value from both blends up to rounding: the cross tangent
        // is one function along the curve.
        net.at(3 * piece + c, inner) = net.at(3 * piece + c, edge) + (side == 0 ? 1.0 : -1.0) * d[static_cast<std::size_t>(c)] / across;
      }
    }
  }
}

BlendNet hermite_blends(const ConnectionCurves& curves, const std::array<NurbsSurface, 2>& bases,
                        const Tension& tension, int spans_v) {
  BlendNet net(kBlendsPerSegment * curves.segments, spans_v);
  const SegmentToPieces into_net(spans_v);
  const CurveOnBase& c0 = curves.base[0];
  const CurveOnBase& c1 = curves.base[1];
  const std::vector<Bezier> bz0 = unit_beziers(c0.curve, curves.segments), bz1 = unit_beziers(c1.curve, curves.segments);
  const std::vector<Vec3> v0 = outward_derivatives(bases[0], c0, curves.segments, 3);
  const std::vector<Vec3> v1 = outward_derivatives(bases[1], c1, curves.segments, 3);
  tbb::parallel_for(0, curves.segments, [&](int i) {
    std::array<Vec3, 4> t0, t1;
    for (int r = 0; r < 4; ++r) {
      t0[static_cast<std::size_t>(r)] = tension.w1 * v0[static_cast<std::size_t>(3 * i + r)];
      t1[static_cast<std::size_t>(r)] = -tension.w2 * v1[static_cast<std::size_t>(3 * i + r)];
    }
    const std::array<Vec3, 4> b0 = cubic_through_thirds(t0), b1 = cubic_through_thirds(t1);
    const Bezier& p0 = bz0[static_cast<std::size_t>(i)];
    const Bezier& p1 = bz1[static_cast<std::size_t>(i)];
    Patch q;
    for (std::size_t j = 0; j < 4; ++j) {
      // Hermite in v to Bezier: the inner rows step a third of the end tangents in.
      q[j] = {p0[j], p0[j] + b0[j] / 3, p1[j] - b1[j] / 3, p1[j]};
    }
    into_net.store(net, i, q);
  });
  return net;
}

}  // namespace brep::connect
