#pragma once
// The connection curve trued up to its face. The curve of step 1 interpolates the trimming
// polygon's images in 3D and leaves the face between them; a face deformed to hold it holds it
// within the gap tolerance, but the curve's tangent then leaves the face's tangent plane by about
// the gap over the net's wavelength (1e-5 rad), and no connection surface through the curve can
// be G1 to the face better than that. So the curve is replaced by the C1 piecewise cubic with
// one piece per blend, joined at the G1 points, that is the least-squares fit to the face's
// points S(c(t)) with its tangent in the face's tangent plane at every joint (two coordinates in
// an orthonormal basis of that plane: the constraint holds by construction). The points fitted
// are those at which the connection's gap is measured (quality.hpp), so the fit's own gap is the
// connection's G0 along that face: connect_faces deforms a face only where it is above the
// tolerance. On the example's faces as given it is 2.2e-8 (the tolerance 2.6e-7).

#include "connect/connection_curves.hpp"
#include "connect/quality.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::connect {

struct FittedCurve {
  geom::NurbsCurve3 curve;
  // The largest distance |C(t) - S(c(t))| at the fitted points: kSamplesPerBlend of every piece,
  // where measure_connection takes the connection's gap.
  double gap = 0.0;
};

// `curve`'s domain curve on `face` over [0, segments]. The result has the same parameter, its
// pieces (one per blend, kBlendsPerSegment per segment) as Bezier segments with triple knots,
// joined C1 with equal spans so that blends built on them meet C1 along it. Throws brep::Error
// (kSingular) when the fit cannot be solved.
FittedCurve curve_fit_to_face(const CurveOnBase& curve, const geom::NurbsSurface& face, int segments);

}  // namespace brep::connect
