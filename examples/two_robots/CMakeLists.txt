# One assemblage on two robot types: the agent Driver of two_robots.cdl, bound to the
# holonomic robot under AuRA and to the Hummer under UGV, built once per binding.
cohort_add_robot(two_robots_holonomic CONFIG two_robots.cdl AGENT Driver ROBOT holonomic)
cohort_add_robot(two_robots_hummer CONFIG two_robots.cdl AGENT Driver ROBOT hummer)
