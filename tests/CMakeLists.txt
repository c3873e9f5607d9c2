# One Catch2 main, compiled once and linked into every test binary.
add_library(cohort_catch_main OBJECT common/catch_main.cpp)
target_link_libraries(cohort_catch_main PUBLIC Catch2::Catch2)

# cohort_add_test(<name> [CORPUS] [SERIAL] SOURCES <files...> LIBS <targets...> [LABELS <label>]
#                 [SKIP_REGEX <regex>]):
# one test binary, each of its TEST_CASEs a ctest test. CORPUS: some of its tests read
# the MissionLab corpus through common/corpus.hpp; they get COHORT_CORPUS_DIR, and ctest
# counts one that printed corpus.hpp's kCorpusSkipped (no corpus, not in CI) as skipped.
# LABELS: the ctest label of every test of the binary (`ctest -L hw`). SKIP_REGEX: a test
# that printed it was skipped (it cannot run here, and says why). SERIAL: its tests run
# alone (ctest's RUN_SERIAL): they run emulated hardware in real time, which a test
# beside them on a two-core machine starves.
function(cohort_add_test name)
  cmake_parse_arguments(ARG "CORPUS;SERIAL" "SKIP_REGEX" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cohort_catch_main Catch2::Catch2 ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  cohort_set_warnings(${name})
  set(properties "")
  if(ARG_CORPUS)
    target_compile_definitions(${name} PRIVATE COHORT_CORPUS_DIR="${COHORT_CORPUS_DIR}")
    list(APPEND properties SKIP_REGULAR_EXPRESSION "skipped: the MissionLab corpus is not at ")
  endif()
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(ARG_SKIP_REGEX)
    list(APPEND properties SKIP_REGULAR_EXPRESSION "${ARG_SKIP_REGEX}")
  endif()
  if(ARG_LABELS)
    list(APPEND properties LABELS ${ARG_LABELS})
  endif()
  if(properties)
    catch_discover_tests(${name} TEST_PREFIX "${name}::" PROPERTIES ${properties})
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}::")
  endif()
endfunction()

add_subdirectory(architecture)
add_subdirectory(cmake)
add_subdirectory(support)
add_subdirectory(mission)
add_subdirectory(lcmtypes)
add_subdirectory(runtime)
add_subdirectory(cnl)
add_subdirectory(cdl)
add_subdirectory(body)
add_subdirectory(odl)
add_subdirectory(render)
add_subdirectory(hw)
add_subdirectory(sim)
add_subdirectory(mlab)
add_subdirectory(net)
add_subdirectory(console)
add_subdirectory(tools)

if(COHORT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
