# Smooth connection surfaces between two trimmed NURBS surfaces (Zhang and Cheng).
brep_add_library(brep_connect connect
  SOURCES base_face.cpp connection_curves.cpp rational_basis.cpp thin_plate.cpp constrained_minimum.cpp
          base_deformation.cpp
  DEPS brep::core
  PRIVATE_DEPS fmt::fmt)
