# The build itself: every translation unit, the generated robot code included, is
# compiled with Cohort's floating-point options (cmake/CohortFloatingPoint.cmake).
add_test(NAME cmake_flags::every_translation_unit_is_compiled_with_ffp_contract_off
  COMMAND ${CMAKE_COMMAND}
    -D COMPILE_COMMANDS=${PROJECT_BINARY_DIR}/compile_commands.json
    "-D GENERATED=scouts.cpp|scouts_main.cpp|formation_robot.cpp|formation_robot_main.cpp"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_floating_point_options.cmake)
