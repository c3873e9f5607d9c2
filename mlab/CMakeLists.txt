# cohort::mlab: the console. CMDL missions resolved against their overlays (plans),
# and carrying them out against the simulator or robots; the mlab tool.
add_library(cohort_mlab STATIC)
add_library(cohort::mlab ALIAS cohort_mlab)

# CMDL: the language and the plan it resolves to.
set(COHORT_MLAB_CMDL_SOURCES
  src/cmdl/lexer.cpp
  src/cmdl/keywords.cpp
  src/cmdl/parser.cpp
  src/cmdl/diagnostic_kinds.cpp
  src/plan/plan.cpp
  src/plan/find_measure.cpp
  src/plan/resolve_overlay.cpp
  src/plan/resolve_world.cpp
  src/plan/resolve_team.cpp
  src/plan/resolve_steps.cpp
  src/plan/make_plan.cpp
  src/plan/load_plan.cpp
  src/plan/describe_plan.cpp
  src/tools/check_mission.cpp
)
# The operator's actions: their words, scripts, and the check against a mission.
set(COHORT_MLAB_OPERATOR_SOURCES
  src/operator/diagnostic_kinds.cpp
  src/operator/operator_words.cpp
  src/operator/operator_action.cpp
  src/operator/operator_script.cpp
  src/operator/check_operator.cpp
  src/operator/personality_file.cpp
)
# The Formation Expert (mlab advise): the rule language, the legs, the advice, --apply.
set(COHORT_MLAB_ADVISE_SOURCES
  src/advise/diagnostic_kinds.cpp
  src/advise/rule_lexer.cpp
  src/advise/rule_parser.cpp
  src/advise/evaluate.cpp
  src/advise/analyse_legs.cpp
  src/advise/advise_legs.cpp
  src/advise/format_advice.cpp
  src/advise/apply_advice.cpp
  src/tools/advise_mission.cpp
)
# Carrying out a plan: the mission executor, the simulator and robot backends, the log.
set(COHORT_MLAB_RUN_SOURCES
  src/run/mission_executor.cpp
  src/run/world_setup.cpp
  src/run/robot_executables.cpp
  src/run/robot_processes.cpp
  src/run/own_lcm_url.cpp
  src/run/run_log.cpp
  src/run/run_info.cpp
  src/run/progress_line.cpp
  src/run/run_result.cpp
  src/run/run_loop.cpp
  src/run/run_pacer.cpp
  src/run/status_reports.cpp
  src/run/operator_input.cpp
  src/run/operator_event.cpp
  src/run/run_operator.cpp
  src/run/team_joystick.cpp
  src/run/operator_parameters.cpp
  src/run/lcm_operator_input.cpp
  src/run/robot_refusals.cpp
  src/run/send_action.cpp
  src/run/run_pictures.cpp
  src/run/sim_run.cpp
  src/run/robots_run.cpp
  src/run/robot_arguments.cpp
  src/run/emulated_run.cpp
  src/run/replay.cpp
)

# Experiments: a run's log scored (the metrics), and batches of runs.
set(COHORT_MLAB_EXPERIMENT_SOURCES
  src/experiment/run_trace.cpp
  src/experiment/metrics.cpp
  src/experiment/csv.cpp
  src/experiment/score_table.cpp
  src/experiment/experiment_spec.cpp
  src/experiment/experiment_plan.cpp
  src/experiment/experiment_results.cpp
  src/experiment/experiment_runner.cpp
  src/experiment/statistics.cpp
  src/experiment/experiment_plots.cpp
  src/experiment/experiment_report.cpp
  src/experiment/teleauto_metrics.cpp
)

target_sources(cohort_mlab PRIVATE ${COHORT_MLAB_CMDL_SOURCES} ${COHORT_MLAB_OPERATOR_SOURCES}
                                   ${COHORT_MLAB_ADVISE_SOURCES} ${COHORT_MLAB_RUN_SOURCES} ${COHORT_MLAB_EXPERIMENT_SOURCES})
target_include_directories(cohort_mlab PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(cohort_mlab PRIVATE src)
target_link_libraries(cohort_mlab PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(cohort_mlab PUBLIC cohort::support cohort::sim cohort::body cohort::odl cohort::render cohort::runtime cohort::runtime_lcm cohort::lcmtypes PkgConfig::LCM
                                  PRIVATE PkgConfig::CAIRO)
# The experiment spec's TOML: Debian's libtomlplusplus-dev, used header-only, in one file
# (experiment_spec.cpp); its directory added only when it is not the compiler's own.
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)
if(NOT TOMLPLUSPLUS_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
  set_source_files_properties(src/experiment/experiment_spec.cpp PROPERTIES INCLUDE_DIRECTORIES "${TOMLPLUSPLUS_INCLUDE_DIR}")
endif()
cohort_set_warnings(cohort_mlab)

# The default robot (CMDL's ROBOT, "mlab-2.0-robot", "robot") is the scouts robot:
# its controller for --inproc, its executable for robot processes.
add_executable(mlab tools/mlab_main.cpp)
# (cohort::cnl for installed_library_dir: the rule base beside an installed mlab.)
target_link_libraries(mlab PRIVATE cohort::mlab cohort::console scouts_controller cohort::command_line cohort::cnl)
# --emulate nomad150 (hummer) starts the built nomad-emulator (hummer-emulator) (hw/).
# mlab experiment's architecture UGV runs the hummer_platoon robot.
target_compile_definitions(mlab PRIVATE COHORT_DEFAULT_ROBOT="$<TARGET_FILE:scouts>"
                           COHORT_UGV_ROBOT="$<TARGET_FILE:hummer_platoon>"
                           COHORT_NOMAD_EMULATOR="$<TARGET_FILE:nomad-emulator>"
                           COHORT_HUMMER_EMULATOR="$<TARGET_FILE:hummer-emulator>"
                           COHORT_MLAB_RULES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/rules")
add_dependencies(mlab scouts hummer_platoon nomad-emulator hummer-emulator)
cohort_set_warnings(mlab)

# The Formation Expert's default rule base (mlab advise), found beside an installed mlab
# in <prefix>/share/cohort/rules, else in the source tree.
install(FILES rules/formation.rules DESTINATION share/cohort/rules)
