# Benchmarks: the engine and OCCT side by side in one process on identical inputs, printing
# medians and ratios. Built only with -DBREP_BUILD_BENCH=ON; never part of the test suite.
add_executable(surface_eval_bench surface_eval_bench.cpp)
target_link_libraries(surface_eval_bench PRIVATE brep::io brep::geom fmt::fmt)
target_compile_options(surface_eval_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(surface_eval_bench ${BREP_OCCT_LIBS})

add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE brep::io fmt::fmt)
target_compile_options(import_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(import_bench ${BREP_OCCT_LIBS})

add_executable(classify_bench classify_bench.cpp)
target_link_libraries(classify_bench PRIVATE brep::io brep::pmc fmt::fmt)
target_compile_options(classify_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(classify_bench ${BREP_OCCT_LIBS})

add_executable(ssi_bench ssi_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/analytic_surfaces.cpp)
target_link_libraries(ssi_bench PRIVATE brep::io brep::ssi fmt::fmt)
target_compile_options(ssi_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(ssi_bench ${BREP_OCCT_LIBS})

add_executable(boolean_bench boolean_bench.cpp)
target_link_libraries(boolean_bench PRIVATE brep::io brep::boolean fmt::fmt)
target_compile_options(boolean_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(boolean_bench ${BREP_OCCT_LIBS})

add_executable(tess_bench tess_bench.cpp)
target_link_libraries(tess_bench PRIVATE brep::io brep::boolean brep::tess fmt::fmt)
target_compile_options(tess_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(tess_bench ${BREP_OCCT_LIBS})

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE brep::io brep::boolean brep::render fmt::fmt)
target_compile_options(render_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(render_bench ${BREP_OCCT_LIBS})

add_executable(connect_bench connect_bench.cpp)
target_link_libraries(connect_bench PRIVATE brep::io brep::connect TBB::tbb fmt::fmt)
target_compile_options(connect_bench PRIVATE ${BREP_WARNINGS})
brep_use_occt(connect_bench ${BREP_OCCT_LIBS} TKOffset TKFillet)
