# The formation robot as a CNL network against the hand-written C++ one.
cohort_add_test(cnl_formation_network_tests SOURCES formation_network_test.cpp
                LIBS formation_robot_controller cohort::sim)
target_compile_definitions(cnl_formation_network_tests PRIVATE COHORT_CORPUS_DIR="${COHORT_CORPUS_DIR}")
