# Tests of the simulator, one binary per area.
cohort_add_test(sim_server_tests SOURCES roster_test.cpp lcm_server_test.cpp fault_plan_test.cpp
                latency_line_test.cpp LIBS cohort::sim)
cohort_add_test(sim_world_tests CORPUS SOURCES world_vehicle_test.cpp world_field_test.cpp world_test.cpp
                world_overlay_test.cpp LIBS cohort::sim)
cohort_add_test(sim_sensors_tests SOURCES sensors_grid_test.cpp sensors_view_test.cpp sensors_reports_test.cpp
                sensors_noise_test.cpp sensors_alloc_test.cpp sensors_sensed_teammates_test.cpp LIBS cohort::sim)
# End-to-end: simserver and formation_robot processes over LCM on loopback, on the
# demo mission's overlay (missions/dogleg.ovl).
cohort_add_test(sim_integration_tests SOURCES integration_test.cpp LIBS cohort::lcmtypes PkgConfig::LCM)
target_compile_definitions(sim_integration_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           SIMSERVER_PATH="$<TARGET_FILE:simserver>"
                           FORMATION_ROBOT_PATH="$<TARGET_FILE:formation_robot>")
add_dependencies(sim_integration_tests simserver formation_robot)
# Signed commands (docs/security.md): a team key against an attacker on the same LCM,
# with the simulation server in this process and formation_robot processes.
cohort_add_test(sim_security_tests SOURCES security_test.cpp LIBS cohort::sim)
target_compile_definitions(sim_security_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           FORMATION_ROBOT_PATH="$<TARGET_FILE:formation_robot>")
add_dependencies(sim_security_tests formation_robot)
