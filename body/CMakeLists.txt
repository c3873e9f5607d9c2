# cohort::body: what a hardware driver plugs into (docs/architecture.md). The Body
# interface (sensors into a Perception, a Command to the actuators) and the parts
# every perception producer shares with the simulator's server: the console's
# mission steps and joystick (TeamInbox), who is alive (PresenceWatch), the
# perception and command link, and the BodyServer that runs bodies in real time.
# HostedBody: a body served from a robot executable's own thread (--hw).
# scripted_body: a test body with a scripted pose and no simulator.
add_library(cohort_body STATIC
  src/team_inbox.cpp
  src/presence_watch.cpp
  src/perception_link.cpp
  src/body_server.cpp
  src/teammate_reports.cpp
  src/hosted_body.cpp
  src/scripted_body.cpp
  src/pose_script.cpp
  src/pose_script_kinds.cpp
)
add_library(cohort::body ALIAS cohort_body)
target_include_directories(cohort_body PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(cohort_body PUBLIC cohort::support cohort::runtime cohort::runtime_lcm cohort::lcmtypes PkgConfig::LCM)
cohort_set_warnings(cohort_body)

add_executable(scripted_body tools/scripted_body_main.cpp)
target_link_libraries(scripted_body PRIVATE cohort::body cohort::command_line)
cohort_set_warnings(scripted_body)
