#pragma once
// The connection curve trued up to its deformed face. The deformation leaves the curve within
// the gap tolerance of the face, but its tangent then leaves the face's tangent plane by about
// the gap over the net's wavelength (1e-5 rad), and no connection surface through the curve can
// be G1 to the face better than that. So, once the face is deformed, the curve is replaced by
// the C1 piecewise cubic with one piece per blend, joined at the G1 points, that is the least
// squares fit to the face's points S(c(t)) with its tangent in the face's tangent plane at
// every joint (hard constraints, one sparse KKT system). The points fitted are those at which
// the connection's gap is measured (quality.hpp), so the fit's own gap is the connection's G0
// along that face. On the seed's test faces it holds the
// face closer than the deformed curve did (2e-8 against 1.6e-7): a piece per third of a segment
// follows S(c(t)) better than one cubic per segment.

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
