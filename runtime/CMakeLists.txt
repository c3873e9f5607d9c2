# cohort::runtime: what every robot executable links (see docs/runtime.md).
add_library(cohort_runtime STATIC)
add_library(cohort::runtime ALIAS cohort_runtime)

# One list per area; each file holds one thing.
set(COHORT_RUNTIME_FORMATION_SOURCES
  src/formation/shape.cpp
  src/formation/stations.cpp
  src/formation/formation_position.cpp
)
set(COHORT_RUNTIME_SCHEMA_SOURCES
  src/schemas/move_to_goal.cpp
  src/schemas/avoid_static_obstacle.cpp
  src/schemas/avoid_robot.cpp
  src/schemas/maintain_formation.cpp
  src/schemas/noise.cpp
  src/schemas/avoid_past.cpp
)
set(COHORT_RUNTIME_AURA_SOURCES
  src/aura/cooperative.cpp
  src/aura/competitive.cpp
)
set(COHORT_RUNTIME_UGV_SOURCES
  src/ugv/steering_arcs.cpp
  src/ugv/turn_arbiter.cpp
  src/ugv/speed_arbiter.cpp
  src/ugv/swept_path.cpp
  src/ugv/maintain_formation_speed.cpp
  src/ugv/maintain_formation_steer.cpp
  src/ugv/steer_to_goal.cpp
  src/ugv/avoid_obstacles_steer.cpp
  src/ugv/goal_speed.cpp
  src/ugv/obstacle_speed.cpp
  src/ugv/hold_steer.cpp
)
set(COHORT_RUNTIME_FSA_SOURCES
  src/fsa/trigger.cpp
  src/fsa/fsa.cpp
)
set(COHORT_RUNTIME_PARAMS_SOURCES
  src/common/diagnostic.cpp
  src/common/read_file.cpp
  src/common/parse_number.cpp
  src/params/parameter_store.cpp
  src/params/personality.cpp
)
set(COHORT_RUNTIME_CONTROLLER_SOURCES
  src/controllers/formation_robot.cpp
)
set(COHORT_RUNTIME_EXEC_SOURCES
  src/exec/executive.cpp
  src/exec/executive_config.cpp
  src/exec/external_tick_clock.cpp
  src/exec/format_number.cpp
  src/exec/manual_clock.cpp
  src/exec/steady_clock.cpp
)

target_sources(cohort_runtime PRIVATE
  ${COHORT_RUNTIME_FORMATION_SOURCES}
  ${COHORT_RUNTIME_SCHEMA_SOURCES}
  ${COHORT_RUNTIME_AURA_SOURCES}
  ${COHORT_RUNTIME_UGV_SOURCES}
  ${COHORT_RUNTIME_FSA_SOURCES}
  ${COHORT_RUNTIME_PARAMS_SOURCES}
  ${COHORT_RUNTIME_EXEC_SOURCES}
  ${COHORT_RUNTIME_CONTROLLER_SOURCES}
)
# cohort/runtime/version.hpp: the project's version, in one place for every tool.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/cohort/runtime/version.hpp @ONLY)
target_include_directories(cohort_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(cohort_runtime PUBLIC Eigen3::Eigen)
target_compile_features(cohort_runtime PUBLIC cxx_std_20)
# Whatever links the runtime (robots, generated controllers, outside projects) computes
# as it does: no fused multiply-add (cmake/CohortFloatingPoint.cmake).
target_compile_options(cohort_runtime INTERFACE ${COHORT_FLOATING_POINT_OPTIONS})
cohort_set_warnings(cohort_runtime)

# cohort::command_line: what a tool's main file links to read its command line
# (cohort/runtime/command_line.hpp, on CLI11). Header-only; only main files use it.
add_library(cohort_command_line INTERFACE)
add_library(cohort::command_line ALIAS cohort_command_line)
target_link_libraries(cohort_command_line INTERFACE cohort::runtime CLI11::CLI11)

# cohort::runtime_lcm: hosting a controller as a robot process on LCM (what robot
# executables link besides the runtime; controllers themselves know nothing of LCM).
add_library(cohort_runtime_lcm STATIC
  src/lcm/convert.cpp
  src/lcm/robot_host.cpp
  src/lcm/robot_main.cpp
)
add_library(cohort::runtime_lcm ALIAS cohort_runtime_lcm)
target_link_libraries(cohort_runtime_lcm PUBLIC cohort::runtime cohort::lcmtypes
                                         PRIVATE $<BUILD_INTERFACE:cohort::command_line>)
cohort_set_warnings(cohort_runtime_lcm)

set_target_properties(cohort_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(cohort_runtime_lcm PROPERTIES EXPORT_NAME runtime_lcm)
install(TARGETS cohort_runtime cohort_runtime_lcm EXPORT CohortTargets ARCHIVE DESTINATION lib)
# command_line.hpp is for Cohort's own tools (it needs CLI11); robot executables get
# their command line compiled in cohort_runtime_lcm.
install(DIRECTORY include/ DESTINATION include PATTERN command_line.hpp EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/cohort/runtime/version.hpp DESTINATION include/cohort/runtime)
