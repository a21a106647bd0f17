# Hierarchical spline surfaces held as rectangular trimmed NURBS patches.
brep_add_library(brep_hss hss
  SOURCES parameter_rect.cpp hierarchical_surface.cpp rectilinear_boundaries.cpp trimmed_levels.cpp continuity.cpp
  DEPS brep::core
  PRIVATE_DEPS fmt::fmt)
