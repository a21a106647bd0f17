add_executable(geom_tour geom_tour.cpp)
target_link_libraries(geom_tour PRIVATE brep::geom fmt::fmt)
target_compile_options(geom_tour PRIVATE ${BREP_WARNINGS})
