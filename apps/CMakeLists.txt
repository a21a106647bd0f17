# The readers of the CLI's own text inputs, apart so that fuzz/ can drive them.
add_library(brep_cli_readers STATIC points_reader.cpp loops_reader.cpp)
target_include_directories(brep_cli_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(brep_cli_readers PRIVATE ${BREP_WARNINGS})
target_link_libraries(brep_cli_readers PUBLIC brep::core PRIVATE fmt::fmt)

add_executable(brep main.cpp cli.cpp arguments.cpp json_writer.cpp model_files.cpp model_summary.cpp
               make_command.cpp info_command.cpp convert_command.cpp classify_command.cpp
               intersect_command.cpp boolean_command.cpp compare_command.cpp mesh_command.cpp
               render_command.cpp trim_command.cpp connect_command.cpp stress_command.cpp)
target_compile_options(brep PRIVATE ${BREP_WARNINGS})
target_link_libraries(brep PRIVATE brep::core brep::pmc brep::ssi brep::boolean brep::tess brep::render brep::connect brep::stress brep_cli_readers fmt::fmt)
brep_link_io(brep)
install(TARGETS brep RUNTIME DESTINATION bin)
