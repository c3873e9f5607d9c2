# cohort::sim: the simulation server's library (the Box2D world built from an ODL
# overlay's scene, vehicles, sensors, the LCM server) and the simserver tool.
add_library(cohort_sim STATIC)
add_library(cohort::sim ALIAS cohort_sim)

# One list per area; each file holds one thing.
set(COHORT_SIM_WORLD_SOURCES
  src/world/holonomic_model.cpp
  src/world/synchro_model.cpp
  src/world/ackermann_model.cpp
  src/world/obstacle_field.cpp
  src/world/contact_counter.cpp
  src/world/world.cpp
)
set(COHORT_SIM_SENSOR_SOURCES
  src/sensors/gaussian.cpp
  src/sensors/report_history.cpp
  src/sensors/sensor_config.cpp
  src/sensors/sensors.cpp
  src/sensors/spatial_grid.cpp
)
set(COHORT_SIM_SERVER_SOURCES
  src/server/roster.cpp
  src/server/simulation.cpp
  src/server/scenario.cpp
  src/server/in_process_team.cpp
  src/server/lcm_server.cpp
  src/server/fault_plan.cpp
  src/server/fault_events.cpp
  src/server/latency_line.cpp
  src/server/reset.cpp
  src/server/sim_state_message.cpp
)

target_sources(cohort_sim PRIVATE
  ${COHORT_SIM_WORLD_SOURCES}
  ${COHORT_SIM_SENSOR_SOURCES}
  ${COHORT_SIM_SERVER_SOURCES}
)
target_include_directories(cohort_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(cohort_sim PRIVATE src)
target_link_libraries(cohort_sim PUBLIC cohort::support cohort::body cohort::odl cohort::render cohort::runtime cohort::runtime_lcm PRIVATE box2d::box2d)
cohort_set_warnings(cohort_sim)

add_executable(simserver tools/simserver_main.cpp)
target_link_libraries(simserver PRIVATE cohort::sim formation_robot_controller cohort::command_line)
cohort_set_warnings(simserver)
