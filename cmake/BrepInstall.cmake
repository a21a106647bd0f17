# Installs the libraries, their headers and a CMake package so that users can write
# find_package(brep) and link brep::geom, brep::core, ...
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(brep_targets GLOBAL PROPERTY BREP_INSTALLED_TARGETS)
install(TARGETS ${brep_targets} EXPORT brepTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module base geom brep ssi pmc boolean tess render hss connect io_step)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module})
    install(DIRECTORY ${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brep
            FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
  endif()
endforeach()
install(DIRECTORY ${PROJECT_BINARY_DIR}/generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brep)
install(EXPORT brepTargets NAMESPACE brep:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brep)
configure_package_config_file(cmake/brepConfig.cmake.in ${PROJECT_BINARY_DIR}/brepConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brep)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brepConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brepConfig.cmake ${PROJECT_BINARY_DIR}/brepConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brep)
