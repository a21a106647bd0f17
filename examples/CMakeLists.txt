add_executable(geom_tour geom_tour.cpp)
target_link_libraries(geom_tour PRIVATE brep::geom fmt::fmt)
target_compile_options(geom_tour PRIVATE ${BREP_WARNINGS})

add_executable(hss_panel hss_panel.cpp)
target_link_libraries(hss_panel PRIVATE brep::hss brep::render fmt::fmt)
target_compile_options(hss_panel PRIVATE ${BREP_WARNINGS})
brep_link_io(hss_panel)

add_executable(connect_surfaces connect_surfaces.cpp)
target_link_libraries(connect_surfaces PRIVATE brep::connect brep::render fmt::fmt)
target_compile_options(connect_surfaces PRIVATE ${BREP_WARNINGS})
brep_link_io(connect_surfaces)

add_executable(connect_cylinders connect_cylinders.cpp)
target_link_libraries(connect_cylinders PRIVATE brep::connect brep::render fmt::fmt)
target_compile_options(connect_cylinders PRIVATE ${BREP_WARNINGS})
brep_link_io(connect_cylinders)
