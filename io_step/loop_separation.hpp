#pragma once
// A face's trims refined where its loops run close to each other, for OCCT's sake. OCCT's wire
// classification (BRepTopAdaptor_FClass2d, which BRepCheck_Analyzer runs on every face with
// more than one wire) samples each pcurve a few times per knot span: a ring between concentric
// B-spline circles 1e-4 wide is refused on four spans and passes on sixty-four (1e-6 wide: on
// 256). Knot insertion changes no curve, only how finely OCCT looks at it.

#include <vector>

#include "geom/nurbs_curve.hpp"

namespace brep::io {

// A span's chord may stray from its curve by this many times the gap to the nearest other
// loop (OCCT told the rings above apart at 12 to 75 times; never at 1200).
inline constexpr double kChordSagPerGap = 10.0;
// At most this many spans per trim: a gap so narrow that more would be needed is left as it is.
inline constexpr int kMaxSeparatingSpans = 4096;

// loops[i][k]: segment k of loop i. Each trim refined until every span's chord sag is at most
// kChordSagPerGap times the trim's distance to the other loops; trims farther than their sag
// from every other loop, and trims within `touching` of one (loops meeting at a vertex), as
// they are.
std::vector<std::vector<geom::NurbsCurve2>> separated_loops(const std::vector<std::vector<const geom::NurbsCurve2*>>& loops,
                                                            double touching);

}  // namespace brep::io
