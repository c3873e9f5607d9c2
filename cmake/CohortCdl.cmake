# cohort_add_robot(<name> CONFIG <team.cdl> [AGENT <agent>] [ROBOT <robot type>]
#                  [INCLUDE_DIRS <dirs...>])
#
# Builds a robot executable <name> from a CDL configuration: cdlc elaborates the
# agent's binding (AGENT: which agent, when the file binds several; ROBOT: bind it to
# this robot type instead) into CNL, then cohort_add_cnl_executable() compiles that
# with cnlc and the C++ compiler. Also defines <name>_controller (the controller
# class alone, header <name>.hpp) for tests and the simulator's in-process mode.
# cdlc reruns when the .cdl file, a file it imports (cdlc's depfile), Cohort's CDL
# library or cdlc itself changes.
function(cohort_add_robot name)
  cmake_parse_arguments(ARG "" "CONFIG;AGENT;ROBOT" "INCLUDE_DIRS" ${ARGN})
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "cohort_add_robot(${name}): CONFIG <file.cdl> is required")
  endif()
  get_filename_component(config "${ARG_CONFIG}" ABSOLUTE)
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/cdl/${name}")
  file(MAKE_DIRECTORY "${out_dir}")
  set(flags "")
  if(ARG_AGENT)
    list(APPEND flags --agent "${ARG_AGENT}")
  endif()
  if(ARG_ROBOT)
    list(APPEND flags --robot "${ARG_ROBOT}")
  endif()
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    get_filename_component(dir "${dir}" ABSOLUTE)
    list(APPEND flags -I "${dir}")
  endforeach()
  set(cnl "${out_dir}/${name}.cnl")
  add_custom_command(
    OUTPUT "${cnl}"
    COMMAND cohort::cdlc ${flags} -o "${cnl}" --depfile "${cnl}.d" "${config}"
    DEPENDS "${config}" cohort::cdlc ${COHORT_CDL_LIBRARY_FILES}
    DEPFILE "${cnl}.d"
    COMMENT "cdlc ${name}: ${config}"
    VERBATIM)
  cohort_add_cnl_executable(${name} "${cnl}")
endfunction()
