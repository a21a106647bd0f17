add_executable(brep main.cpp cli.cpp)
target_compile_options(brep PRIVATE ${BREP_WARNINGS})
target_link_libraries(brep PRIVATE brep::geom fmt::fmt)
install(TARGETS brep RUNTIME DESTINATION bin)
