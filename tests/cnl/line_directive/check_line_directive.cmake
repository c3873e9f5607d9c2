# Compiles a CNL network whose procedure body holds a C++ error and checks that the
# C++ compiler reports it at the .cnl file's line (the #line directives cnlc emits).
# -D CNLC=... CXX=... NETWORK=... OUT=... LINE=... INCLUDES="a|b|c"
execute_process(COMMAND "${CNLC}" -o "${OUT}/bad_body" "${NETWORK}" RESULT_VARIABLE cnlc_status
                ERROR_VARIABLE cnlc_errors)
if(NOT cnlc_status EQUAL 0)
  message(FATAL_ERROR "cnlc refused the network (it is valid CNL):\n${cnlc_errors}")
endif()
set(flags -std=c++20 -fsyntax-only)
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I "${dir}")
endforeach()
execute_process(COMMAND "${CXX}" ${flags} "${OUT}/bad_body.cpp" RESULT_VARIABLE cxx_status
                OUTPUT_VARIABLE cxx_out ERROR_VARIABLE cxx_errors)
if(cxx_status EQUAL 0)
  message(FATAL_ERROR "the C++ compiler accepted a body with an undeclared name")
endif()
get_filename_component(name "${NETWORK}" NAME)
if(NOT cxx_errors MATCHES "${name}:${LINE}:[0-9]+: error: [^\n]*scael")
  message(FATAL_ERROR "the error is not reported at ${name}:${LINE}:\n${cxx_errors}")
endif()
message(STATUS "reported at ${name}:${LINE}")
