#pragma once
// Connection curves, constructed and aligned (the smooth-connection seed, section 4): the
// closed cubic through the images S_k(V_i) of each trimming polygon (centripetal knots, eq.
// 2-3) and the same-parameter cubic through the V_i in the domain; the centroids and mean
// normals (eq. 4-5) and the cubic Bezier centroid line between them; a plane at each end of it
// (osculating, from its first and second derivatives) and the two outermost points where each
// plane meets its curve; both curves subdivided concurrently from those points until on both,
// consecutive points are closer than eps/2 and every chord within eps/2 of its arc; and the
// closed cubics through the aligned points D^k_i, again in 3D and in the domain.
//
// The final curves take the points at uniform parameters 0, 1, ..., N (where the seed leaves
// the parametrisation open): then the Bezier segments of both curves have equal parameter
// spans, so blends built on them join C1 exactly along the curves (eq. 12-13).

#include <array>
#include <vector>

#include "connect/base_face.hpp"
#include "geom/nurbs_curve.hpp"
#include "geom/piece_samples.hpp"

namespace brep::connect {

struct CurveOnBase {
  geom::NurbsCurve3 curve;          // C_k over [0, N], through points[i] at i
  geom::NurbsCurve2 domain_curve;   // its parameters in S_k's domain, the same t
  std::vector<geom::Vec3> points;   // D^k_i, i = 0 .. N - 1
  std::vector<geom::Vec2> domain_points;
  // domain_curve(N) - domain_curve(0): zero, or one period in u for a loop around a closed face
  // (then the domain curve runs on the unrolled face, unrolled_face.hpp).
  geom::Vec2 drift = geom::Vec2::Zero();
  // The curve runs against the polygon's order (so that both curves turn the same way about the
  // centroid line): the trimmed region is then on its right.
  bool reversed = false;
  geom::Vec3 centroid = geom::Vec3::Zero();  // P_ctd, eq. 4
  geom::Vec3 normal = geom::Vec3::Zero();    // N_ctd, eq. 5, unit, turned towards the other curve
};

struct ConnectionCurves {
  std::array<CurveOnBase, 2> base;
  geom::NurbsCurve3 centroid_line;  // the cubic Bezier from P0_ctd to P1_ctd
  int segments = 0;                 // N
};

struct CurveOptions {
  double eps = 0.0;            // the alignment distance; must be positive
  int max_points = 4096;       // D^k_i per curve before the subdivision gives up
};

// Throws brep::Error naming the face (0 or 1) when a polygon is bad (check_polygon), when the
// faces cannot be connected (their centroids coincide, the mean normal vanishes, an end plane
// meets its curve fewer than twice) or when eps asks for more than max_points points.
ConnectionCurves connection_curves(const BaseFace& a, const BaseFace& b, const CurveOptions& options);

// The domain curve sampled alike on every segment [i, i + 1] (piece i), at `local` parameters
// of it in [0, 1]. Throws brep::Error when the curve's pieces are not the `segments` unit spans
// that connection_curves makes.
geom::PieceSamples<2> domain_samples(const CurveOnBase& curve, int segments, std::vector<double> local);

// The connection's size, what its tolerances are relative to: the largest distance of the
// aligned points from the first face's centroid.
double connection_size(const ConnectionCurves& curves);

}  // namespace brep::connect
