configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/base/version.hpp @ONLY)
brep_add_library(brep_base base SOURCES budget.cpp error.cpp memory_policy.cpp replace_file.cpp PRIVATE_DEPS fmt::fmt)
