# The robot executables that ship with Cohort, each compiled from its CNL network.
# Tests, benchmarks and the simulator's in-process mode link <name>_controller.
cohort_add_cnl_executable(formation_robot formation_robot.cnl)
