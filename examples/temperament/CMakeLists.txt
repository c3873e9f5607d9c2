# Rovers that declare their own personality in CDL (the traits the console's sliders
# move): CDL -> cdlc -> CNL (its trait statements) -> cnlc -> the robot executable.
cohort_add_robot(temperament CONFIG temperament.cdl)
