# Fails when a Catch2 test name would not reach ctest whole: catch_discover_tests splits
# a name at ';' (CMake's list separator) into tests that run nothing and pass, and a name
# that starts with '-' is read as an option of the test binary.
# -D ROOT=<Cohort's source tree>
set(offenders "")
file(GLOB_RECURSE files LIST_DIRECTORIES false "${ROOT}/tests/*.cpp")
foreach(file IN LISTS files)
  file(STRINGS "${file}" semicolons REGEX "TEST_CASE\\(\"[^\"]*;")
  file(STRINGS "${file}" dashes REGEX "TEST_CASE\\(\"-")
  if(semicolons OR dashes)
    string(REPLACE "${ROOT}/" "" shown "${file}")
    list(APPEND offenders "${shown}")
  endif()
endforeach()
if(offenders)
  list(JOIN offenders "\n  " text)
  message(FATAL_ERROR "a TEST_CASE name with ';' or a leading '-' (ctest cannot run it whole) in:\n  ${text}")
endif()
message(STATUS "every TEST_CASE name reaches ctest whole")
