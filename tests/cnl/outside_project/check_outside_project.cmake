# Installs the build tree into a fresh prefix, builds tests/cnl/outside_project
# against it with find_package(Cohort), and runs the robot executable it made.
# -D BUILD_DIR=<Cohort's build> SOURCE_DIR=<outside project> WORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${prefix}")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
set(robot "${WORK_DIR}/build/wanderer")
run("${robot}" --help)
# The controller is made and its parameters are the network's: a key it lacks is refused.
execute_process(COMMAND "${robot}" --id 0 --param no_such_key=1 RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "no_such_key")
  message(FATAL_ERROR "wanderer --param no_such_key=1: status ${status}, ${err}")
endif()
execute_process(COMMAND "${robot}" --id 0 --param top_speed=50 RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "top_speed")
  message(FATAL_ERROR "wanderer --param top_speed=50 (out of range): status ${status}, ${err}")
endif()
message(STATUS "outside project built and ran: ${robot}")
