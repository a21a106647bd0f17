# Smooth connection surfaces between two trimmed NURBS surfaces (Zhang and Cheng).
brep_add_library(brep_connect connect
  SOURCES base_face.cpp connection_curves.cpp rational_basis.cpp thin_plate.cpp constrained_minimum.cpp cuthill_mckee_ordering.cpp block_band_cholesky.cpp knot_continuity.cpp
          base_deformation.cpp blend_net.cpp initial_blends.cpp blend_optimization.cpp curve_fit_to_face.cpp unrolled_face.cpp quality.cpp connect.cpp
  DEPS brep::core
  PRIVATE_DEPS TBB::tbb fmt::fmt)
