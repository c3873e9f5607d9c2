# cohort::mission: CMDL's mission commands and the one table of what each means
# (keyword, unit, point, motion, default formation, done-rule). Under the runtime, the
# compilers, the simulator and the console alike.
add_library(cohort_mission STATIC
  src/mission_command.cpp
)
add_library(cohort::mission ALIAS cohort_mission)
target_include_directories(cohort_mission PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(cohort_mission PUBLIC cohort::support)
cohort_set_warnings(cohort_mission)

set_target_properties(cohort_mission PROPERTIES EXPORT_NAME mission)
install(TARGETS cohort_mission EXPORT CohortTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
