add_executable(brep main.cpp cli.cpp arguments.cpp json_writer.cpp model_files.cpp model_summary.cpp
               make_command.cpp info_command.cpp)
target_compile_options(brep PRIVATE ${BREP_WARNINGS})
target_link_libraries(brep PRIVATE brep::core fmt::fmt)
install(TARGETS brep RUNTIME DESTINATION bin)
