include(GoogleTest)

# Shared test helpers: random NURBS entities and shape comparisons.
add_library(brep_test_support STATIC support/analytic_surfaces.cpp support/random_nurbs.cpp support/shape_compare.cpp
            support/mesh_readers.cpp support/coaxial_volumes.cpp)
target_include_directories(brep_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brep_test_support PUBLIC brep::geom GTest::gtest)
target_compile_options(brep_test_support PRIVATE ${BREP_WARNINGS})

# brep_add_test(NAME SOURCES... [DEPS ...] [TIMEOUT SEC]): one executable per area, registered
# with CTest (each test may take TIMEOUT seconds, 300 unless given).
function(brep_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE brep_test_support GTest::gtest_main ${ARG_DEPS})
  target_compile_options(${name} PRIVATE ${BREP_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()

brep_add_test(base_test SOURCES
  base/memory_policy_test.cpp
  DEPS brep::base)

brep_add_test(geom_test SOURCES
  geom/knot_vector_test.cpp
  geom/nurbs_curve_test.cpp
  geom/nurbs_surface_test.cpp
  geom/curve_operations_test.cpp
  geom/surface_operations_test.cpp
  geom/bezier_patch_test.cpp
  geom/closest_point_test.cpp
  geom/interpolation_test.cpp
  geom/joining_test.cpp
  geom/curve_intersection_test.cpp
  geom/fitting_test.cpp
  geom/arc_length_test.cpp geom/adaptive_quadrature_test.cpp
  geom/coordinate_map_test.cpp
  DEPS fmt::fmt)

brep_add_test(brep_test SOURCES
  brep/csg_tree_test.cpp
  brep/edge_linking_test.cpp
  brep/mass_properties_test.cpp
  brep/primitives_test.cpp
  brep/text_format_test.cpp
  brep/validity_test.cpp
  brep/user_trimming_test.cpp
  DEPS brep::core fmt::fmt)

brep_add_test(connect_test SOURCES
  connect/connect_test.cpp
  DEPS brep::connect brep::core fmt::fmt)

brep_add_test(hss_test SOURCES
  hss/hss_test.cpp
  DEPS brep::hss brep::core fmt::fmt)

brep_add_test(pmc_test SOURCES
  pmc/ray_patch_test.cpp
  pmc/classify_test.cpp
  pmc/classify_2d_test.cpp
  pmc/shell_placement_test.cpp
  DEPS brep::pmc fmt::fmt)

brep_add_test(apps_test SOURCES apps/cli_test.cpp)
target_compile_definitions(apps_test PRIVATE BREP_CLI_PATH="$<TARGET_FILE:brep>"
                           BREP_EXAMPLES_DATA="${PROJECT_SOURCE_DIR}/examples/data"
                           BREP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/apps/data"
                           BREP_WITH_OCCT=$<BOOL:${BREP_WITH_OCCT}>)
add_dependencies(apps_test brep)

if(BREP_WITH_OCCT)
  add_subdirectory(oracle)
endif()

brep_add_test(ssi_test SOURCES
  ssi/test_surfaces.cpp
  ssi/normal_cone_test.cpp
  ssi/ssi_test.cpp
  DEPS brep::ssi fmt::fmt)

brep_add_test(boolean_test SOURCES
  boolean/boolean_test.cpp
  DEPS brep::boolean fmt::fmt)

brep_add_test(tess_test SOURCES
  tess/domain_triangulation_test.cpp
  tess/tessellate_test.cpp
  tess/mesh_files_test.cpp
  DEPS brep::tess brep::boolean fmt::fmt)

brep_add_test(render_test SOURCES
  render/render_test.cpp
  DEPS brep::render brep::boolean fmt::fmt)

# The examples run as tests too: each must finish and report what it promises.
if(BREP_BUILD_EXAMPLES)
  add_test(NAME Examples.HssPanel COMMAND hss_panel ${CMAKE_CURRENT_BINARY_DIR}/examples_out)
  set_tests_properties(Examples.HssPanel PROPERTIES TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "trimmed shell: 7 faces, 28 edges \\(4 free, along the domain's sides\\), 0 other defects")
  add_test(NAME Examples.ConnectSurfaces COMMAND connect_surfaces ${CMAKE_CURRENT_BINARY_DIR}/examples_out)
  set_tests_properties(Examples.ConnectSurfaces PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "wrote .*connect_hermite_zebra.png")
  add_test(NAME Examples.ConnectCylinders COMMAND connect_cylinders ${CMAKE_CURRENT_BINARY_DIR}/examples_out)
  set_tests_properties(Examples.ConnectCylinders PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "wrote .*cylinders_w1")
endif()

# The fixed-seed stress run takes about two minutes alone.
brep_add_test(stress_test SOURCES stress/stress_test.cpp DEPS brep::stress fmt::fmt TIMEOUT 1200)
target_compile_definitions(stress_test PRIVATE BREP_STRESS_DATA="${CMAKE_CURRENT_SOURCE_DIR}/stress/data")
