# Differential stress testing of the Booleans (issue 12): generated cases in families that
# target failure, each run in its own process, checked by closed forms, OCCT and
# inclusion-exclusion.
brep_add_library(brep_stress stress
  SOURCES shape_spec.cpp closed_forms.cpp case_generator.cpp case_report.cpp case_runner.cpp step_judgement.cpp
          isolated_run.cpp stress_run.cpp
  DEPS brep::core brep::pmc brep::boolean
  PRIVATE_DEPS TBB::tbb fmt::fmt)
brep_link_io(brep_stress)
