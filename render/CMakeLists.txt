# Ray-traced pictures of trimmed-NURBS models (PNG), shaded and zebra.
find_package(PNG REQUIRED)
brep_add_library(brep_render render
  SOURCES trim_grid.cpp ray_scene.cpp camera.cpp render.cpp png_file.cpp
  DEPS brep::core brep::pmc
  PRIVATE_DEPS TBB::tbb fmt::fmt PNG::PNG)
