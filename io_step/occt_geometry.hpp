#pragma once
// INTERNAL to io_step/, tests/oracle and bench/: exact conversion between the engine's NURBS
// and OCCT's B-spline geometry. This header includes OCCT; nothing else of the engine may.

#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <gp_Trsf.hxx>

#include "geom/nurbs_curve.hpp"
#include "geom/nurbs_surface.hpp"

namespace brep::io {

Handle(Geom_BSplineCurve) to_occt(const geom::NurbsCurve3& c);
Handle(Geom2d_BSplineCurve) to_occt(const geom::NurbsCurve2& c);
Handle(Geom_BSplineSurface) to_occt(const geom::NurbsSurface& s);

// Periodic and unclamped OCCT B-splines become clamped NURBS with the same shape on the same
// parameter domain. Throws brep::Error on data the engine cannot hold (degree above its limit).
geom::NurbsCurve3 from_occt(const Geom_BSplineCurve& c);
geom::NurbsCurve2 from_occt(const Geom2d_BSplineCurve& c);
geom::NurbsSurface from_occt(const Geom_BSplineSurface& s);
// The curve on [first, last] (periodic curves: anywhere, at most one period long). OCCT's own
// Segment leaves weights uninitialised on periodic rational curves (OCCT 7.6, found by
// valgrind): trimming goes through these instead.
geom::NurbsCurve3 from_occt(const Geom_BSplineCurve& c, double first, double last);
geom::NurbsCurve2 from_occt(const Geom2d_BSplineCurve& c, double first, double last);
// Any curve on [first, last]: trimmed curves as their basis curves (same parameter), B-splines
// as above, lines as the degree-1 segment OCCT's
// converter would make (without its trimmed curve and B-spline objects: most edges of machined
// parts are lines), the rest through GeomConvert / Geom2dConvert.
geom::NurbsCurve3 trimmed_from_occt(const Handle(Geom_Curve)& c, double first, double last);
geom::NurbsCurve2 trimmed_from_occt(const Handle(Geom2d_Curve)& c, double first, double last);
// The curve on [first, last] in its own parameter, within `tolerance`: a degree-7 Hermite
// fit of its jets (geom/hermite_fit.hpp). A conic converted exactly has the rational arcs'
// parameter instead, which agrees with the angle only at the arcs' ends. Throws brep::Error
// (kNotConverged) when the fit does not reach the tolerance.
geom::NurbsCurve2 fitted_from_occt(const Handle(Geom2d_Curve)& c, double first, double last, double tolerance);
// The curve moved by `t` as OCCT moves its own (Geom_Geometry::Transformed: each control
// point by gp_Trsf, weights kept), so that a located edge's curve is converted once and moved
// instead of copied by OCCT first (BRep_Tool::Curve's copy of a B-spline of 100 poles).
geom::NurbsCurve3 transformed(const geom::NurbsCurve3& c, const gp_Trsf& t);

}  // namespace brep::io
