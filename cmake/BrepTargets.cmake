# Helpers that give every project target the same warnings and layout.

set(BREP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual)
if(BREP_WERROR)
  list(APPEND BREP_WARNINGS -Werror)
endif()

# Instruction set. Homogeneous control points are four doubles: one AVX register. "auto"
# builds for x86-64-v3 (AVX2, FMA) when the building machine has it; "baseline" builds
# binaries for any x86-64; anything else is passed to -march as it is.
set(BREP_ARCH "auto" CACHE STRING "Target instruction set: auto, baseline, or a -march value")
set(BREP_ARCH_FLAGS "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(BREP_ARCH STREQUAL "auto")
    if(EXISTS /proc/cpuinfo)
      file(READ /proc/cpuinfo brep_cpuinfo)
      if(brep_cpuinfo MATCHES " avx2 " AND brep_cpuinfo MATCHES " fma " AND brep_cpuinfo MATCHES " bmi2 ")
        set(BREP_ARCH_FLAGS -march=x86-64-v3)
      endif()
    endif()
  elseif(NOT BREP_ARCH STREQUAL "baseline")
    set(BREP_ARCH_FLAGS -march=${BREP_ARCH})
  endif()
endif()
message(STATUS "brep: instruction set flags: ${BREP_ARCH_FLAGS}")
add_compile_options(${BREP_ARCH_FLAGS})
# -std=c++20 (no GNU extensions) turns off fused multiply-add contraction; the evaluators
# are chains of multiply-adds, and fused ones are both faster and more accurate.
add_compile_options(-ffp-contract=fast)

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

# brep_link_io(TARGET): io_step/ (STEP, IGES, BREP files) when the build has OCCT, with
# BREP_WITH_OCCT defined 1 or 0 so that the code can say what it was built without.
function(brep_link_io target)
  if(BREP_WITH_OCCT)
    target_link_libraries(${target} PRIVATE brep::io)
    target_compile_definitions(${target} PRIVATE BREP_WITH_OCCT=1)
  else()
    target_compile_definitions(${target} PRIVATE BREP_WITH_OCCT=0)
  endif()
endfunction()
