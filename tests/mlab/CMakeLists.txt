# Tests of the console: CMDL and plans, the mission executor, runs of the corpus missions.
cohort_add_test(mlab_executor_tests SOURCES executor_test.cpp LIBS cohort::mlab)
# A run's pace (--realtime, pause, single step), on a wall clock passed in by hand.
cohort_add_test(mlab_pacer_tests SOURCES run_pacer_test.cpp LIBS cohort::mlab)
# The LCM URL a run picks for itself (its port and its robots' link ports free).
cohort_add_test(mlab_own_lcm_url_tests SOURCES own_lcm_url_test.cpp LIBS cohort::mlab)
# End to end: the mlab executable on Cohort's missions (missions/) and the corpus
# missions, in process, with robot processes, and with robots started on their own
# (--robots).
cohort_add_test(mlab_missions_tests CORPUS SOURCES missions_test.cpp LIBS cohort::lcmtypes PkgConfig::LCM)
target_compile_definitions(mlab_missions_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           MLAB_PATH="$<TARGET_FILE:mlab>" SCOUTS_PATH="$<TARGET_FILE:scouts>"
                           SIMSERVER_PATH="$<TARGET_FILE:simserver>")
add_dependencies(mlab_missions_tests mlab scouts simserver)

# CMDL: the parser, plans, the corpus scripts, the golden files (testdata/cmdl, rewritten
# by scripts/regen-cmdl-golden with cmdl_check) and `mlab check`.
cohort_add_test(mlab_cmdl_tests CORPUS SOURCES cmdl_parser_test.cpp cmdl_plan_test.cpp cmdl_corpus_test.cpp
                cmdl_golden_test.cpp check_mission_test.cpp LIBS cohort::mlab)
target_compile_definitions(mlab_cmdl_tests PRIVATE COHORT_CMDL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata/cmdl")
# `mlab check` on its own, for scripts/regen-cmdl-golden.
add_executable(cmdl_check cmdl_check_main.cpp)
target_link_libraries(cmdl_check PRIVATE cohort::mlab)
cohort_set_warnings(cmdl_check)
# The demo mission's trajectory hash, pinned (mlab's library, the scouts in process).
cohort_add_test(mlab_determinism_tests SOURCES determinism_test.cpp LIBS cohort::mlab scouts_controller)
target_compile_definitions(mlab_determinism_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
# The operator's actions and scripts: parser, formatter, the golden scripts
# (testdata/operator, rewritten by scripts/regen-operator-golden with operator_check).
cohort_add_test(mlab_operator_tests SOURCES operator_action_test.cpp operator_script_test.cpp operator_golden_test.cpp
                operator_send_test.cpp LIBS cohort::mlab scouts_controller)
target_compile_definitions(mlab_operator_tests PRIVATE
                           COHORT_OPERATOR_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata/operator")
add_executable(operator_check operator_check_main.cpp)
target_link_libraries(operator_check PRIVATE cohort::mlab scouts_controller)
cohort_set_warnings(operator_check)
# The operator in runs of the mlab executable: in process and with robot processes.
cohort_add_test(mlab_operator_run_tests SOURCES operator_run_test.cpp LIBS cohort::lcmtypes PkgConfig::LCM)
target_compile_definitions(mlab_operator_run_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>"
                           TEMPERAMENT_PATH="$<TARGET_FILE:temperament>"
                           COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           COHORT_OPERATOR_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata/operator")
add_dependencies(mlab_operator_run_tests mlab scouts temperament)
# The report's teleautonomy experiments on the corpus missions, with the shipped
# operator scripts (missions/operators).
cohort_add_test(mlab_operator_experiments_tests CORPUS SOURCES operator_experiments_test.cpp LIBS)
target_compile_definitions(mlab_operator_experiments_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>"
                           COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions" COHORT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
add_dependencies(mlab_operator_experiments_tests mlab scouts)
# The Formation Expert (mlab advise): the golden rule bases (testdata/rules, rewritten by
# scripts/regen-rules-golden with advise_check), the legs, --apply (checked, and run with
# the mlab executable) and every corpus mission advised.
cohort_add_test(mlab_advise_tests CORPUS SOURCES advise_golden_test.cpp advise_test.cpp LIBS cohort::mlab)
target_compile_definitions(mlab_advise_tests PRIVATE
                           COHORT_RULES_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata/rules"
                           COHORT_RULES_DIR="${PROJECT_SOURCE_DIR}/mlab/rules"
                           COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions" MLAB_PATH="$<TARGET_FILE:mlab>")
add_dependencies(mlab_advise_tests mlab scouts)
add_executable(advise_check advise_check_main.cpp)
target_link_libraries(advise_check PRIVATE cohort::mlab)
cohort_set_warnings(advise_check)
# The teleautonomy tasks' metrics (mlab/src/experiment/teleauto_metrics.*) on states made by hand.
cohort_add_test(mlab_teleauto_metrics_tests SOURCES teleauto_metrics_test.cpp LIBS cohort::mlab)
target_include_directories(mlab_teleauto_metrics_tests PRIVATE ${PROJECT_SOURCE_DIR}/mlab/src)
# The report's teleautonomy tasks (missions/forage, graze, herd) run by mlab with and
# without their operator scripts, scored from their logs.
cohort_add_test(mlab_teleauto_tasks_tests SOURCES teleauto_tasks_test.cpp LIBS cohort::mlab)
target_include_directories(mlab_teleauto_tasks_tests PRIVATE ${PROJECT_SOURCE_DIR}/mlab/src)
target_compile_definitions(mlab_teleauto_tasks_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>"
                           FORAGER_PATH="$<TARGET_FILE:forager>" GRAZER_PATH="$<TARGET_FILE:grazer>"
                           HERD_PATH="$<TARGET_FILE:herd>" COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
add_dependencies(mlab_teleauto_tasks_tests mlab forager grazer herd)
# Why teams stall in obstacle fields (docs/experiments.md): a unit-center line pinned
# in testdata/stall/pinned without avoid-past, through it with.
cohort_add_test(mlab_stall_tests SOURCES stall_test.cpp LIBS cohort::mlab scouts_controller)
target_compile_definitions(mlab_stall_tests PRIVATE COHORT_STALL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata/stall")
# Experiments: a run's log scored (mlab score's metrics), the statistics, and
# `mlab experiment` end to end (the mlab executable).
cohort_add_test(mlab_experiment_tests SOURCES score_test.cpp statistics_test.cpp experiment_test.cpp
                LIBS cohort::mlab scouts_controller)
target_compile_definitions(mlab_experiment_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           MLAB_PATH="$<TARGET_FILE:mlab>")
add_dependencies(mlab_experiment_tests mlab)
