# Helpers that give every project target the same warnings and layout.

set(BREP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wnull-dereference)
if(BREP_WERROR)
  list(APPEND BREP_WARNINGS -Werror)
endif()

# brep_add_library(NAME ALIAS SOURCES... [DEPS ...])
# Public headers sit beside their sources and are included from the repository root
# ("geom/nurbs_surface.hpp"), so the root is the include directory of every module.
function(brep_add_library name alias)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  add_library(brep::${alias} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:include/brep>)
  target_compile_options(${name} PRIVATE ${BREP_WARNINGS})
  target_compile_features(${name} PUBLIC cxx_std_20)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${alias})
  if(ARG_DEPS)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  endif()
  if(ARG_PRIVATE_DEPS)
    target_link_libraries(${name} PRIVATE ${ARG_PRIVATE_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY BREP_INSTALLED_TARGETS ${name})
endfunction()

# OCCT headers are third-party: include them as system headers so that their warnings
# do not drown the project's own. Only io_step/, tests/oracle and bench/ call this.
function(brep_use_occt target)
  target_include_directories(${target} SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${ARGN})
endfunction()
