# The trash collector of the report's Figure 17: CDL -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(trash_collector CONFIG trash_collector.cdl)
