#pragma once
// The checks every SSI result must pass whatever the case (and the analytic surfaces).

#include "geom/nurbs_surface.hpp"
#include "ssi/ssi.hpp"
#include "tests/support/analytic_surfaces.hpp"

namespace brep::test {

using geom::Vec3;

// Asserts (gtest) what every result must satisfy: each point within the point tolerance of
// both surfaces at its parameters, and the measured deviations within the fit tolerance and
// true on dense samples.
void expect_valid(const geom::NurbsSurface& a, const geom::NurbsSurface& b, const ssi::SsiResult& r,
                  const ssi::SsiOptions& options = {});

}  // namespace brep::test
