# Point membership classification: ray/patch intersection, box trees, points against solids.
brep_add_library(brep_pmc pmc
  SOURCES box_tree.cpp classify.cpp ray_patch.cpp shell_placement.cpp
  DEPS brep::core
  PRIVATE_DEPS TBB::tbb)
