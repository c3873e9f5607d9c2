# cohort::cdl: the CDL compiler as a library (docs/cdl.md); cdlc, its thin main;
# lib/, the architecture libraries (aura, ugv) and robot types written in CDL.
add_library(cohort_cdl STATIC
  src/lexer.cpp
  src/parser.cpp
  src/load.cpp
  src/elaborate.cpp
  src/elaborate_parameters.cpp
  src/elaborate_behaviors.cpp
  src/elaborate_coordination.cpp
  src/elaborate_fsa.cpp
  src/elaborate_personality.cpp
  src/elaborate_cnl.cpp
  src/dump.cpp
  src/diagnostic_kinds.cpp
  src/dot.cpp
  src/source_text.cpp
  src/verify_cnl.cpp
)
add_library(cohort::cdl ALIAS cohort_cdl)
target_include_directories(cohort_cdl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cohort_cdl PUBLIC cohort::cnl cohort::mission cohort::support)
cohort_set_warnings(cohort_cdl)

add_executable(cdlc tools/cdlc_main.cpp)
add_executable(cohort::cdlc ALIAS cdlc)
target_link_libraries(cdlc PRIVATE cohort::cdl cohort::command_line)
target_compile_definitions(cdlc PRIVATE COHORT_CDL_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/lib"
                                       COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
cohort_set_warnings(cdlc)

file(GLOB COHORT_CDL_LIBRARY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cdl)
set(COHORT_CDL_LIBRARY_FILES ${COHORT_CDL_LIBRARY_FILES} CACHE INTERNAL "The .cdl files of Cohort's CDL library")

set_target_properties(cdlc PROPERTIES EXPORT_NAME cdlc)
install(TARGETS cdlc EXPORT CohortTargets RUNTIME DESTINATION bin)
install(FILES ${COHORT_CDL_LIBRARY_FILES} DESTINATION share/cohort/cdl)
