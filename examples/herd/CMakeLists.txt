# The herd (the report's herding task): CDL -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(herd CONFIG herd.cdl)
