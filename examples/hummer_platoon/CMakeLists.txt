# The Hummer platoon: CDL (ugv architecture) -> cdlc -> CNL -> cnlc -> C++ -> robot executable.
cohort_add_robot(hummer_platoon CONFIG hummer_platoon.cdl)
