# Team configurations in CDL, each built into a robot executable by cohort_add_robot
# (CDL -> cdlc -> CNL -> cnlc -> C++) and run in the simulator by tests/examples.
add_subdirectory(trash_collector)
add_subdirectory(hummer_platoon)
add_subdirectory(two_robots)
add_subdirectory(forager)
add_subdirectory(temperament)
add_subdirectory(grazer)
add_subdirectory(herd)
