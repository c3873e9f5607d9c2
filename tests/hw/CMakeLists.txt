# The hardware drivers: the Nomad codec against the reference's example packets,
# the byte streams over real ptys, the host's side of the line and the driver against
# the emulators over real ptys. Every test is labelled hw (`ctest -L hw`).
cohort_add_test(hw_codec_tests SOURCES nomad_codec_test.cpp LIBS cohort::hw LABELS hw)
cohort_add_test(hw_stream_tests SOURCES stream_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_line_tests SOURCES nomad_line_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_tools_tests SOURCES tools_test.cpp LIBS LABELS hw)
target_compile_definitions(hw_tools_tests PRIVATE NOMADCTL_PATH="$<TARGET_FILE:nomadctl>"
                           NOMAD_EMULATOR_PATH="$<TARGET_FILE:nomad-emulator>")
add_dependencies(hw_tools_tests nomadctl nomad-emulator)
cohort_add_test(hw_body_tests SOURCES nomad_body_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_robot_tests SOURCES robot_hw_test.cpp LIBS cohort::hw_emulators cohort::runtime_lcm LABELS hw)
target_compile_definitions(hw_robot_tests PRIVATE SCOUTS_PATH="$<TARGET_FILE:scouts>")
add_dependencies(hw_robot_tests scouts)
cohort_add_test(hw_cognachrome_tests SOURCES cognachrome_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_vision_formation_tests SOURCES vision_formation_test.cpp
                LIBS cohort::hw_emulators cohort::runtime_lcm LABELS hw)
target_compile_definitions(hw_vision_formation_tests PRIVATE SCOUTS_PATH="$<TARGET_FILE:scouts>")
add_dependencies(hw_vision_formation_tests scouts)
cohort_add_test(hw_emulate_run_tests CORPUS SERIAL SOURCES emulate_run_test.cpp LIBS LABELS hw)
target_compile_definitions(hw_emulate_run_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>"
                           HUMMER_PLATOON_PATH="$<TARGET_FILE:hummer_platoon>"
                           COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
add_dependencies(hw_emulate_run_tests mlab scouts nomad-emulator hummer_platoon hummer-emulator)
cohort_add_test(hw_hummer_bus_tests SOURCES hummer_bus_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_hummer_controller_tests SOURCES hummer_controller_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_hummer_classes_tests SOURCES hummer_classes_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_hummer_body_tests SOURCES hummer_body_test.cpp LIBS cohort::hw_emulators LABELS hw)
cohort_add_test(hw_hummer_robot_tests SOURCES hummer_robot_test.cpp LIBS cohort::hw_emulators cohort::runtime_lcm LABELS hw)
target_compile_definitions(hw_hummer_robot_tests PRIVATE HUMMERCTL_PATH="$<TARGET_FILE:hummerctl>"
                           HUMMER_EMULATOR_PATH="$<TARGET_FILE:hummer-emulator>"
                           HUMMER_PLATOON_PATH="$<TARGET_FILE:hummer_platoon>"
                           HUMMER_EXPERIMENT_PATH="$<TARGET_FILE:hummer-experiment>"
                           OPERATORS_DIR="${PROJECT_SOURCE_DIR}/missions/operators")
add_dependencies(hw_hummer_robot_tests hummerctl hummer-emulator hummer_platoon hummer-experiment)
