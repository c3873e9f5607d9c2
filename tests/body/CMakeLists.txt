# Tests of the body interface: the BodyServer and TeamInbox on memq with a manual
# clock, pose scripts and their diagnostics, and a mission run through mlab run
# --robots over scripted bodies.
cohort_add_test(body_tests SOURCES body_server_test.cpp pose_script_test.cpp LIBS cohort::body)
cohort_add_test(body_robots_tests SOURCES robots_run_test.cpp LIBS cohort::lcmtypes PkgConfig::LCM)
target_compile_definitions(body_robots_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>" SCOUTS_PATH="$<TARGET_FILE:scouts>"
                           SCRIPTED_BODY_PATH="$<TARGET_FILE:scripted_body>")
add_dependencies(body_robots_tests mlab scouts scripted_body)
