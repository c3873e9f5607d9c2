# cohort::mission: the table of mission-command semantics: that it agrees with itself
# and with the runtime's formation names.
cohort_add_test(mission_tests SOURCES mission_command_test.cpp
                LIBS cohort::mission cohort::runtime)
