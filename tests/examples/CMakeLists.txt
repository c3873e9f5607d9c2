# The examples run in the simulator, each compiled from its .cdl file in the build.
cohort_add_test(example_scouts_tests SOURCES scouts_test.cpp LIBS scouts_controller cohort::sim)
target_compile_definitions(example_scouts_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
cohort_add_test(example_trash_collector_tests SOURCES trash_collector_test.cpp LIBS trash_collector_controller cohort::sim)
target_compile_definitions(example_trash_collector_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")

# The Hummer platoon (ugv architecture) on the course of testdata/hummer_course.ovl.
cohort_add_test(example_hummer_platoon_tests SOURCES hummer_platoon_test.cpp LIBS hummer_platoon_controller cohort::sim)
target_compile_definitions(example_hummer_platoon_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")

# One assemblage (examples/two_robots) built for a holonomic team (aura) and a Hummer team (ugv).
cohort_add_test(example_two_robots_tests SOURCES two_robots_test.cpp
  LIBS two_robots_holonomic_controller two_robots_hummer_controller cohort::sim)
target_compile_definitions(example_two_robots_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
cohort_add_test(example_forager_tests SOURCES forager_test.cpp LIBS forager_controller cohort::sim)
target_compile_definitions(example_forager_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
# The scouts robot's parameter keys: in process, and the built executable started with them.
cohort_add_test(example_scouts_keys_tests SOURCES scouts_keys_test.cpp LIBS scouts_controller cohort::lcmtypes)
target_compile_definitions(example_scouts_keys_tests PRIVATE SCOUTS_PATH="$<TARGET_FILE:scouts>")
add_dependencies(example_scouts_keys_tests scouts)
# The Hummer lot: the platoon driven through mlab by a scripted operator, by compass
# heading and speed (missions/hummer_lot, missions/operators/hummer_lot.op).
cohort_add_test(example_hummer_lot_tests SOURCES hummer_lot_test.cpp LIBS cohort::lcmtypes PkgConfig::LCM)
target_compile_definitions(example_hummer_lot_tests PRIVATE MLAB_PATH="$<TARGET_FILE:mlab>"
  HUMMER_PLATOON_PATH="$<TARGET_FILE:hummer_platoon>" COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
add_dependencies(example_hummer_lot_tests mlab hummer_platoon)
# A robot bound `with teammates sensed` (testdata/passive_driver.cdl) on the same course.
cohort_add_robot(passive_driver CONFIG testdata/passive_driver.cdl)
cohort_add_test(example_passive_driver_tests SOURCES passive_driver_test.cpp LIBS passive_driver_controller cohort::sim)
target_compile_definitions(example_passive_driver_tests PRIVATE
  COHORT_EXAMPLES_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
