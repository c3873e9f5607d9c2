# Installs the build tree into a fresh prefix, builds tests/cnl/outside_project
# against it with find_package(Cohort), checks that the robot code it generated was
# compiled with -ffp-contract=off, and runs the robot executables it made.
# -D BUILD_DIR=<Cohort's build> SOURCE_DIR=<outside project> WORK_DIR=<scratch>
#    FP_CHECK=<tests/cmake/check_floating_point_options.cmake>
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
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${CMAKE_COMMAND}" -D "COMPILE_COMMANDS=${WORK_DIR}/build/compile_commands.json"
    "-D GENERATED=wanderer.cpp|wanderer_main.cpp|courier.cpp|courier_main.cpp" -P "${FP_CHECK}")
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
run("${WORK_DIR}/build/courier" --help)
execute_process(COMMAND "${WORK_DIR}/build/courier" --id 0 --param courier_sphere=-1 RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "courier_sphere")
  message(FATAL_ERROR "courier --param courier_sphere=-1: status ${status}, ${err}")
endif()
message(STATUS "outside project built and ran: ${robot} and courier")
