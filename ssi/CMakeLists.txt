# Surface/surface intersection of untrimmed NURBS surfaces.
brep_add_library(brep_ssi ssi
  SOURCES branch_fit.cpp contact.cpp coplanar_planes.cpp edge_crossings.cpp march.cpp meeting_point.cpp normal_cone.cpp offset_surfaces.cpp
          pair_search.cpp piece_tree.cpp
          ssi.cpp surface_pair.cpp tangent_curve.cpp
  DEPS brep::geom
  PRIVATE_DEPS fmt::fmt)
