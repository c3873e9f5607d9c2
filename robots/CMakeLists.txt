# The robot executables that ship with Cohort, each compiled from its CNL network.
# Tests, benchmarks and the simulator's in-process mode link <name>_controller.
cohort_add_cnl_executable(formation_robot formation_robot.cnl)
# The default robot of mlab (CMDL's ROBOT, "mlab-2.0-robot", "robot"): the formation
# scouts, Balch's robot as a CDL configuration with the original's parameter keys.
cohort_add_robot(scouts CONFIG scouts.cdl)
