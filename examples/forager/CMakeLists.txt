# The forager: CDL -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(forager CONFIG forager.cdl)
