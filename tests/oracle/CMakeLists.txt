# Cross-checks against OCCT on identical inputs.
brep_add_test(oracle_test SOURCES samples.cpp geom_oracle_test.cpp elementary_surface_test.cpp import_test.cpp export_test.cpp
              face_pcurves_test.cpp wire_starts_test.cpp
              classify_oracle_test.cpp ssi_oracle_test.cpp boolean_oracle_test.cpp tess_oracle_test.cpp
              hss_export_test.cpp connect_export_test.cpp occt_primitives.cpp boolean_matrix_test.cpp
              DEPS brep::io brep::pmc brep::ssi brep::boolean brep::tess brep::hss brep::connect brep::stress fmt::fmt)
brep_use_occt(oracle_test ${BREP_OCCT_LIBS} TKSTL)
target_compile_definitions(oracle_test PRIVATE BREP_EXAMPLES_DATA="${PROJECT_SOURCE_DIR}/examples/data"
                           BREP_ORACLE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
