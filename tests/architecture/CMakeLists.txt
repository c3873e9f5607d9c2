# The module boundaries docs/architecture.md draws, checked on what the compiler
# really included (Ninja's record of each object's headers) and what targets link.
if(NOT CMAKE_GENERATOR MATCHES "Ninja")
  return()
endif()

# cohort_add_boundary_test(<name> FORBIDDEN <regex> [TARGETS <targets whose objects and links count>]
#                          [OBJECTS <object files>])
function(cohort_add_boundary_test name)
  cmake_parse_arguments(ARG "" "FORBIDDEN" "TARGETS;OBJECTS" ${ARGN})
  set(objects ${ARG_OBJECTS})
  set(links "")
  foreach(target IN LISTS ARG_TARGETS)
    list(APPEND objects "$<TARGET_OBJECTS:${target}>")
    list(APPEND links "$<TARGET_PROPERTY:${target},LINK_LIBRARIES>")
  endforeach()
  add_test(NAME "architecture::${name}"
    COMMAND ${CMAKE_COMMAND} "-DNINJA=${CMAKE_MAKE_PROGRAM}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
            "-DOBJECTS=$<JOIN:${objects},|>" "-DLINKS=$<JOIN:${links},|>" "-DFORBIDDEN=${ARG_FORBIDDEN}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deps.cmake)
endfunction()

set(mlab_run_dir ${PROJECT_BINARY_DIR}/mlab/CMakeFiles/cohort_mlab.dir/src/run)
cohort_add_boundary_test("ODL and pictures include and link no Box2D (nor the simulator)"
  FORBIDDEN "box2d|cohort/sim/" TARGETS cohort_odl cohort_render)
cohort_add_boundary_test("mlab's --robots and replay code include no Box2D (nor the simulator)"
  FORBIDDEN "box2d|cohort/sim/"
  OBJECTS ${mlab_run_dir}/robots_run.cpp.o ${mlab_run_dir}/replay.cpp.o ${mlab_run_dir}/run_loop.cpp.o
          ${mlab_run_dir}/run_pictures.cpp.o ${mlab_run_dir}/run_result.cpp.o ${mlab_run_dir}/run_info.cpp.o)
