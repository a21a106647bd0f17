brep_add_library(brep_core core
  SOURCES
    csg_tree.cpp
    mass_properties.cpp
    region_faces.cpp
    shell_components.cpp
    trim_projection.cpp
    primitives.cpp
    radial_pairing.cpp
    solid.cpp
    text_format.cpp
    trim_loop.cpp
    trimmed_patch.cpp
    user_trimming.cpp
    validity.cpp
  DEPS brep::geom
  PRIVATE_DEPS fmt::fmt)
