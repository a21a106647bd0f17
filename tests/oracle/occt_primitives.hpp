#pragma once
// The stress generator's primitives built by OCCT itself on its analytic surfaces (planes,
// spheres, cylinders, cones, tori), and OCCT's Booleans and volumes of them: the reference
// for placements that have no closed form. OCCT intersects analytic surfaces far more
// accurately than it does their NURBS forms (1e-9 against 1e-7 to 1e-6 relative).

#include <TopoDS_Shape.hxx>

#include "boolean/boolean.hpp"
#include "stress/shape_spec.hpp"

namespace brep::test {

// The blob has no analytic form: it is the engine's exact NURBS solid converted.
TopoDS_Shape occt_primitive(const stress::ShapeSpec& spec);

// BRepAlgoAPI_Fuse, _Common or _Cut of the two, and the result's volume by BRepGProp at
// relative accuracy 1e-10; throws brep::Error where OCCT fails.
double occt_boolean_volume(boolean::Operation op, const TopoDS_Shape& a, const TopoDS_Shape& b);

}  // namespace brep::test
