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
  src/ugv/teleautonomy_steer.cpp
  src/ugv/teleautonomy_speed.cpp
  src/ugv/noise_steer.cpp
)
set(COHORT_RUNTIME_FSA_SOURCES
  src/fsa/trigger.cpp
  src/fsa/fsa.cpp
)
set(COHORT_RUNTIME_PARAMS_SOURCES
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
target_include_directories(cohort_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(cohort_runtime PUBLIC cohort::support cohort::mission Eigen3::Eigen)
target_compile_features(cohort_runtime PUBLIC cxx_std_20)
# Whatever links the runtime (robots, generated controllers, outside projects) computes
# as it does: no fused multiply-add (cmake/CohortFloatingPoint.cmake).
target_compile_options(cohort_runtime INTERFACE ${COHORT_FLOATING_POINT_OPTIONS})
cohort_set_warnings(cohort_runtime)

# cohort::runtime_lcm: hosting a controller as a robot process on LCM (what robot
# executables link besides the runtime; controllers themselves know nothing of LCM).
add_library(cohort_runtime_lcm STATIC
  src/lcm/command_gate.cpp
  src/lcm/command_mac.cpp
  src/lcm/command_sender.cpp
  src/lcm/convert.cpp
  src/lcm/message_check.cpp
  src/lcm/robot_hardware.cpp
  src/lcm/robot_host.cpp
  src/lcm/robot_main.cpp
  src/lcm/handle_any.cpp
  src/lcm/signer.cpp
  src/lcm/team_key.cpp
  src/lcm/verifier.cpp
)
add_library(cohort::runtime_lcm ALIAS cohort_runtime_lcm)
# libsodium: the team key's HMAC (crypto_auth, docs/security.md).
target_link_libraries(cohort_runtime_lcm PUBLIC cohort::runtime cohort::lcmtypes
                                         PRIVATE $<BUILD_INTERFACE:cohort::command_line> PkgConfig::SODIUM)
cohort_set_warnings(cohort_runtime_lcm)

set_target_properties(cohort_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(cohort_runtime_lcm PROPERTIES EXPORT_NAME runtime_lcm)
install(TARGETS cohort_runtime cohort_runtime_lcm EXPORT CohortTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
