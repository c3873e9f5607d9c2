# cohort_add_cnl_executable(<name> <network.cnl>
#                           [INCLUDE_DIRS <dirs...>] [NAMESPACE <c++ namespace>])
#
# Compiles a CNL network with cnlc and builds it into a robot executable <name>
# (runtime + LCM host, and the hardware drivers of `--hw` in Cohort's own build), plus
# a static library <name>_controller holding the
# controller class alone, for tests, benchmarks and the simulator's in-process
# mode (its header is <name>.hpp). cnlc reruns when the .cnl file, any file it
# uses (from cnlc's depfile), the behavior library or cnlc itself changes.
#
# Shipped with Cohort: after find_package(Cohort) an outside project calls it the
# same way. The generated code is compiled with Cohort's floating-point options
# (-ffp-contract=off, cmake/CohortFloatingPoint.cmake), which cohort::runtime carries
# to everything that links it, so a robot built here or there moves the same.
function(cohort_add_cnl_executable name network)
  cmake_parse_arguments(ARG "" "NAMESPACE" "INCLUDE_DIRS" ${ARGN})
  get_filename_component(network "${network}" ABSOLUTE)
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/cnl/${name}")
  set(base "${out_dir}/${name}")
  set(flags "")
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    get_filename_component(dir "${dir}" ABSOLUTE)
    list(APPEND flags -I "${dir}")
  endforeach()
  if(ARG_NAMESPACE)
    list(APPEND flags --namespace "${ARG_NAMESPACE}")
  endif()
  file(MAKE_DIRECTORY "${out_dir}")
  add_custom_command(
    OUTPUT "${base}.hpp" "${base}.cpp" "${base}_main.cpp"
    COMMAND cohort::cnlc ${flags} -o "${base}" --depfile "${base}.d" "${network}"
    DEPENDS "${network}" cohort::cnlc ${COHORT_CNL_LIBRARY_FILES}
    DEPFILE "${base}.d"
    COMMENT "cnlc ${name}: ${network}"
    VERBATIM)
  add_library(${name}_controller STATIC "${base}.cpp" "${base}.hpp")
  target_include_directories(${name}_controller PUBLIC "${out_dir}")
  target_link_libraries(${name}_controller PUBLIC cohort::runtime)
  add_executable(${name} "${base}_main.cpp")
  # The hardware drivers --hw offers, where this build has them (Cohort's own build;
  # an installed Cohort's robots run against simulators only).
  target_link_libraries(${name} PRIVATE ${name}_controller cohort::runtime_lcm $<TARGET_NAME_IF_EXISTS:cohort_hw_robot>)
endfunction()
