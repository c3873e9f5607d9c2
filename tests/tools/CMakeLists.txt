# Every tool's command line (cohort/support/command_line.hpp): --help and --version
# exit 0, --version printing the tool's name and Cohort's version, and an unknown
# option exits 2 with CLI11's message. One test per tool and case.

# cohort_add_cli_tests(<name> <target> [ARGS <words before the flag>] [CASES <cases>]):
# the cases (default: help version unknown_option) of check_cli.cmake for `target`
# run as `target ARGS FLAG`; `name` is what its usage and --version call it.
function(cohort_add_cli_tests name target)
  cmake_parse_arguments(ARG "" "" "ARGS;CASES" ${ARGN})
  if(NOT ARG_CASES)
    set(ARG_CASES help version unknown_option)
  endif()
  set(what_help "--help: the usage on stdout, exit 0")
  set(what_version "--version: its name and Cohort's version, exit 0")
  set(what_unknown_option "an unknown option: CLI11's message on stderr, exit 2")
  # A list in one -D argument of add_test would be split: pass it joined by '|'.
  list(JOIN ARG_ARGS "|" args)
  foreach(case IN LISTS ARG_CASES)
    add_test(NAME "tools_cli::${name} ${what_${case}}"
      COMMAND ${CMAKE_COMMAND}
        "-DEXE=$<TARGET_FILE:${target}>" "-DNAME=${name}" "-DVERSION=${PROJECT_VERSION}" "-DCASE=${case}"
        "-DARGS=${args}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
  endforeach()
endfunction()

# The unknown option comes after a command line that is otherwise whole (an input,
# a robot's --id), so that it is the one error.
cohort_add_cli_tests(cdlc cdlc ARGS ${PROJECT_SOURCE_DIR}/robots/scouts.cdl)
cohort_add_cli_tests(cnlc cnlc ARGS ${PROJECT_SOURCE_DIR}/robots/formation_robot.cnl)
cohort_add_cli_tests(simserver simserver)
cohort_add_cli_tests(mlab mlab CASES help version)  # without a command: "A subcommand is required"
cohort_add_cli_tests("mlab check" mlab ARGS check mission CASES help unknown_option)
cohort_add_cli_tests("mlab run" mlab ARGS run mission CASES help unknown_option)
cohort_add_cli_tests("mlab replay" mlab ARGS replay run.lcmlog CASES help unknown_option)
# Robot executables: the main every one shares (robot_main), from CNL and from CDL.
cohort_add_cli_tests(formation_robot formation_robot ARGS --id 0)
cohort_add_cli_tests(scouts scouts ARGS --id 0)
# The test body (a driver's pattern).
cohort_add_cli_tests(scripted_body scripted_body ARGS --id 0)
# The Nomad's tools: the actuator test program and the emulator.
cohort_add_cli_tests(nomadctl nomadctl ARGS --port /dev/null gs)
cohort_add_cli_tests(nomad-emulator nomad-emulator ARGS --start 0,0,0)
