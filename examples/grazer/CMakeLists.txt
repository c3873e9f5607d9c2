# The grazer (the report's grazing task): CDL -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(grazer CONFIG grazer.cdl)
