# The LCM message types over memq://, their failure modes, and the channel names.
# cohort::runtime is linked for its enums, which the .lcm constants must match.
cohort_add_test(lcmtypes_tests
  SOURCES round_trip_test.cpp decode_failure_test.cpp enum_constants_test.cpp channels_test.cpp
  LIBS cohort::lcmtypes cohort::runtime)
