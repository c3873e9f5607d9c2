# cohort::cnl: the CNL compiler as a library (docs/cnl.md); cnlc, its thin main;
# lib/, the behavior library written in CNL. What generated controllers include is
# the runtime's (cohort/runtime/generated_support.hpp).
add_library(cohort_cnl STATIC
  src/lexer.cpp
  src/parser.cpp
  src/checker.cpp
  src/emitter.cpp
  src/dump.cpp
  src/compiler.cpp
  src/tool_support.cpp
  src/diagnostic_kinds.cpp
)
add_library(cohort::cnl ALIAS cohort_cnl)
target_include_directories(cohort_cnl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cohort_cnl PUBLIC cohort::support)
cohort_set_warnings(cohort_cnl)

add_executable(cnlc tools/cnlc_main.cpp)
add_executable(cohort::cnlc ALIAS cnlc)
target_link_libraries(cnlc PRIVATE cohort::cnl cohort::command_line)
target_compile_definitions(cnlc PRIVATE COHORT_CNL_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lib")
cohort_set_warnings(cnlc)

# The behavior library; cohort_add_cnl_executable() makes every network depend on it.
file(GLOB COHORT_CNL_LIBRARY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cnl)
set(COHORT_CNL_LIBRARY_FILES ${COHORT_CNL_LIBRARY_FILES} CACHE INTERNAL "The .cnl files of the behavior library")

# Installed with the tools: cnlc and the library.
set_target_properties(cnlc PROPERTIES EXPORT_NAME cnlc)
install(TARGETS cnlc EXPORT CohortTargets RUNTIME DESTINATION bin)
install(FILES ${COHORT_CNL_LIBRARY_FILES} DESTINATION share/cohort/cnl)
