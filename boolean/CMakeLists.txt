# Boolean set operations on trimmed-NURBS solids (the seed's section 5).
brep_add_library(brep_boolean boolean
  SOURCES arrangement.cpp boolean.cpp collinear_edges.cpp cut_curves.cpp face_merging.cpp result_solids.cpp unmatched_edges.cpp
  DEPS brep::core
  PRIVATE_DEPS brep::ssi brep::pmc TBB::tbb fmt::fmt)
