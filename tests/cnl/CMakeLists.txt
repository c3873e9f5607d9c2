# The formation robot as a CNL network against the hand-written C++ one.
cohort_add_test(cnl_formation_network_tests SOURCES formation_network_test.cpp
                LIBS formation_robot_controller cohort::sim)
target_compile_definitions(cnl_formation_network_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")

# A C++ error in a procedure body is reported by the C++ compiler at the .cnl line.
get_target_property(COHORT_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME cnl_line_directive::a_cpp_error_in_a_procedure_body_is_reported_at_the_cnl_line
  COMMAND ${CMAKE_COMMAND}
    -D CNLC=$<TARGET_FILE:cnlc>
    -D CXX=${CMAKE_CXX_COMPILER}
    -D NETWORK=${CMAKE_CURRENT_SOURCE_DIR}/line_directive/bad_body.cnl
    -D OUT=${CMAKE_CURRENT_BINARY_DIR}
    -D LINE=11
    "-D INCLUDES=${PROJECT_SOURCE_DIR}/runtime/include|${PROJECT_SOURCE_DIR}/mission/include|${PROJECT_SOURCE_DIR}/support/include|${COHORT_EIGEN_INCLUDES}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/line_directive/check_line_directive.cmake)

# find_package(Cohort) from an outside project, against this build installed; its
# generated robot code is compiled with Cohort's floating-point options.
add_test(NAME cnl_install::an_outside_project_builds_a_robot_from_cnl_with_find_package_Cohort
  COMMAND ${CMAKE_COMMAND}
    -D BUILD_DIR=${PROJECT_BINARY_DIR}
    -D SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/outside_project
    -D WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/outside_project
    -D FP_CHECK=${PROJECT_SOURCE_DIR}/tests/cmake/check_floating_point_options.cmake
    -P ${CMAKE_CURRENT_SOURCE_DIR}/outside_project/check_outside_project.cmake)
add_subdirectory(library)

# The golden files (testdata/, scripts/regen-cnl-golden): every ok_*.cnl compiled by
# cnlc into a controller library cnl_golden_<name>_controller (the robot executables
# are left out of the default build), all linked into the golden test.
file(GLOB cnl_golden_ok_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testdata/ok_*.cnl)
set(cnl_golden_controllers "")
foreach(ok_file IN LISTS cnl_golden_ok_files)
  get_filename_component(stem "${ok_file}" NAME_WE)
  string(REGEX REPLACE "^ok_" "cnl_golden_" target "${stem}")
  cohort_add_cnl_executable(${target} "${ok_file}")
  set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  list(APPEND cnl_golden_controllers ${target}_controller)
endforeach()
cohort_add_test(cnl_golden_tests SOURCES golden_test.cpp LIBS cohort::cnl ${cnl_golden_controllers})
target_compile_definitions(cnl_golden_tests PRIVATE COHORT_CNL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
cohort_add_test(cnl_diagnostic_kinds_tests SOURCES diagnostic_kinds_test.cpp LIBS cohort::cnl)
