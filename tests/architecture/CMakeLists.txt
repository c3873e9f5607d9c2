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

# The hardware drivers stand on the body and the runtime: no simulator, no Box2D, no
# overlays (the emulators may read overlays, never the simulator). And the runtime,
# which every robot executable links, knows no driver and no serial library: the
# drivers are linked into the robot executables (cmake/CohortCnl.cmake), not into it.
cohort_add_boundary_test("the hardware drivers include and link no simulator, Box2D or overlay"
  FORBIDDEN "box2d|cohort/sim/|cohort_sim|cohort::sim|cohort/odl/|cohort_odl|cohort::odl" TARGETS cohort_hw)
cohort_add_boundary_test("the hardware emulators include and link no simulator nor Box2D"
  FORBIDDEN "box2d|cohort/sim/|cohort_sim|cohort::sim" TARGETS cohort_hw_emulators)
cohort_add_boundary_test("the runtime includes and links no driver and no serial library"
  FORBIDDEN "libserial|LIBSERIAL|cohort/hw/|cohort_hw|cohort::hw" TARGETS cohort_runtime cohort_runtime_lcm)

# The compilers stand on cohort::support alone: what cnl's and cdl's objects include
# and what the compilers link, no file under cnl/ or cdl/ that names a runtime header
# (the CNL library's .cnl files aside), and no runtime in what they link, however deep.
cohort_add_boundary_test("the compilers include and link no runtime"
  FORBIDDEN "cohort/runtime/|cohort_runtime|cohort::runtime" TARGETS cohort_cnl cohort_cdl cnlc cdlc)
add_test(NAME "architecture::no file under cnl/ or cdl/ includes a runtime header"
  COMMAND ${CMAKE_COMMAND} -D ROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_runtime_includes.cmake)

# Every target `target` links, directly or through the targets it links, in `out`.
function(cohort_linked_targets target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    get_target_property(real ${t} ALIASED_TARGET)
    if(real)
      set(t ${real})
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(links ${t} LINK_LIBRARIES)
      if(links)
        list(APPEND queue ${links})
      endif()
    endif()
    get_target_property(interface_links ${t} INTERFACE_LINK_LIBRARIES)
    if(interface_links)
      list(APPEND queue ${interface_links})
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
foreach(compiler IN ITEMS cohort_cnl cohort_cdl cnlc cdlc)
  cohort_linked_targets(${compiler} linked)
  if(cohort_runtime IN_LIST linked)
    message(FATAL_ERROR "${compiler} links the runtime (through: ${linked}); the compilers link cohort::support")
  endif()
endforeach()

# Test names that ctest can run: no ';' (catch_discover_tests splits there), no leading '-'.
add_test(NAME "architecture::every test name reaches ctest whole, with no ';' and no leading '-'"
  COMMAND ${CMAKE_COMMAND} -D ROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)
