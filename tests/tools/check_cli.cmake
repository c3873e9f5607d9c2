# One case of a tool's command line, as every Cohort tool reads it
# (cohort/support/command_line.hpp):
#   help            --help prints the usage on stdout, nothing on stderr, exit 0
#   version         --version prints "NAME VERSION" on stdout and nothing else, exit 0
#   unknown_option  --no-such-option: nothing on stdout, CLI11's message on stderr, exit 2
# -D EXE=<the tool> NAME=<its name, and its subcommand's> VERSION=<PROJECT_VERSION>
#    CASE=<case> [ARGS=<words before the flag, joined by '|': a subcommand, or what
#    the tool needs>]
string(REPLACE "|" ";" ARGS "${ARGS}")
set(flag_help --help)
set(flag_version --version)
set(flag_unknown_option --no-such-option)
if(NOT DEFINED flag_${CASE})
  message(FATAL_ERROR "unknown case '${CASE}'")
endif()
execute_process(COMMAND "${EXE}" ${ARGS} ${flag_${CASE}}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(ran "${EXE} ${ARGS} ${flag_${CASE}}: exit ${status}\nstdout:\n${out}\nstderr:\n${err}")

if(CASE STREQUAL "help")
  string(FIND "${out}" "\nUsage: ${NAME} [OPTIONS]" usage_at)
  if(NOT status EQUAL 0 OR NOT err STREQUAL "" OR usage_at EQUAL -1 OR NOT out MATCHES "-h,--help")
    message(FATAL_ERROR "expected exit 0 and the usage of '${NAME}' on stdout\n${ran}")
  endif()
elseif(CASE STREQUAL "version")
  if(NOT status EQUAL 0 OR NOT err STREQUAL "" OR NOT out STREQUAL "${NAME} ${VERSION}\n")
    message(FATAL_ERROR "expected exit 0 and exactly '${NAME} ${VERSION}' on stdout\n${ran}")
  endif()
else()
  # The message names the tool (not its subcommand) and the word refused.
  string(REGEX MATCH "^[^ ]+" tool "${NAME}")
  set(message "${tool}: The following argument was not expected: --no-such-option\nRun with --help for more information.\n")
  if(NOT status EQUAL 2 OR NOT out STREQUAL "" OR NOT err STREQUAL message)
    message(FATAL_ERROR "expected exit 2 and CLI11's message on stderr:\n${message}\n${ran}")
  endif()
endif()
