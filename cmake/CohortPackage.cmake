# What `cmake --install` puts in place for find_package(Cohort): the exported
# targets, the package's config and version files, and the CNL CMake function.
include(CMakePackageConfigHelpers)
set(COHORT_CMAKE_DIR lib/cmake/Cohort)
install(EXPORT CohortTargets NAMESPACE cohort:: DESTINATION ${COHORT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/CohortConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CohortConfig.cmake INSTALL_DESTINATION ${COHORT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CohortConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CohortConfig.cmake ${PROJECT_BINARY_DIR}/CohortConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/CohortCnl.cmake ${CMAKE_CURRENT_LIST_DIR}/CohortCdl.cmake DESTINATION ${COHORT_CMAKE_DIR})
