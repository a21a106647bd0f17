# libFuzzer targets (clang only): configure with -DBREP_FUZZ=ON and CC=clang CXX=clang++;
# scripts/fuzz.sh does it. Everything is built with AddressSanitizer and UBSan.
function(brep_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE ${BREP_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

brep_add_fuzzer(btx_reader_fuzz SOURCES btx_reader_fuzz.cpp DEPS brep::core brep::pmc)
brep_add_fuzzer(nurbs_fuzz SOURCES nurbs_fuzz.cpp DEPS brep::geom)
brep_add_fuzzer(trim_loops_fuzz SOURCES trim_loops_fuzz.cpp DEPS brep::core)
brep_add_fuzzer(cli_readers_fuzz SOURCES cli_readers_fuzz.cpp DEPS brep_cli_readers)
brep_add_fuzzer(boolean_fuzz SOURCES boolean_fuzz.cpp DEPS brep::boolean brep::core)
if(BREP_WITH_OCCT)
  brep_add_fuzzer(step_import_fuzz SOURCES step_import_fuzz.cpp DEPS brep::io)
endif()
