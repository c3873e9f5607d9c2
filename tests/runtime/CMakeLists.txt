# One binary per runtime area.
cohort_add_test(runtime_formation_tests SOURCES formation_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_executive_tests SOURCES executive_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_params_tests CORPUS SOURCES params_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_fsa_tests SOURCES fsa_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_ugv_tests SOURCES ugv_arbiter_test.cpp ugv_formation_test.cpp ugv_behavior_test.cpp
                ugv_drive_test.cpp ugv_config_test.cpp ugv_teleautonomy_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_schemas_tests SOURCES schemas_test.cpp avoid_past_test.cpp aura_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_controller_tests SOURCES formation_robot_test.cpp LIBS cohort::runtime)
cohort_add_test(runtime_lcm_tests SOURCES robot_host_test.cpp message_check_test.cpp command_auth_test.cpp
                LIBS cohort::runtime_lcm)
