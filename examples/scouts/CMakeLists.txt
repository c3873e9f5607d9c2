# The formation scouts: CDL -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(scouts CONFIG scouts.cdl)
