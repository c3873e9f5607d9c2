# cohort::lcmtypes: Cohort's LCM message types (package cohort, C++ headers generated
# by lcm-gen at build time) and the channel naming scheme (include/cohort/lcmtypes/).
# See docs/messages.md.
set(COHORT_LCM_FILES
  # Nested types.
  lcmt_vec2.lcm
  lcmt_pose2.lcm
  lcmt_obstacle.lcm
  lcmt_teammate.lcm
  lcmt_object.lcm
  lcmt_loop_stats.lcm
  lcmt_trait.lcm
  lcmt_auth_stats.lcm
  # Robot lifecycle.
  lcmt_robot_birth.lcm
  lcmt_robot_heartbeat.lcm
  lcmt_robot_death.lcm
  # Control loop.
  lcmt_perception.lcm
  lcmt_command.lcm
  lcmt_robot_status.lcm
  # Console to robots.
  lcmt_mission_step.lcm
  lcmt_teleautonomy.lcm
  lcmt_parameter_change.lcm
  lcmt_parameter_refusal.lcm
  # Simulator.
  lcmt_sim_control.lcm
  lcmt_sim_clock.lcm
  lcmt_sim_robot.lcm
  lcmt_sim_object.lcm
  lcmt_sim_state.lcm
  # The console.
  lcmt_mission_progress.lcm
  lcmt_run_info.lcm
  lcmt_operator_action.lcm
  lcmt_operator_request.lcm
  lcmt_fault_event.lcm
  # Authentication (--team-key).
  lcmt_signed.lcm
)

cohort_lcm_generate(cohort_lcmtypes FILES ${COHORT_LCM_FILES})
add_library(cohort::lcmtypes ALIAS cohort_lcmtypes)
target_include_directories(cohort_lcmtypes INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# channels.hpp uses std::span.
target_compile_features(cohort_lcmtypes INTERFACE cxx_std_20)

set_target_properties(cohort_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)
install(TARGETS cohort_lcmtypes EXPORT CohortTargets)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/cohort_lcmtypes_lcmgen/" DESTINATION include)
