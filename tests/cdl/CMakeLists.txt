# The golden files (testdata/, scripts/regen-cdl-golden): every fail_*.cdl with cdlc's
# whole stderr, every ok_*.cdl with its --dump-cnl output, which cnlc must accept.
cohort_add_test(cdl_golden_tests SOURCES golden_test.cpp LIBS cohort::cdl cohort::cnl)
target_compile_definitions(cdl_golden_tests PRIVATE
  COHORT_CDL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
  COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
# The catalogue of cdlc's diagnostics, and the kinds no golden file can show.
cohort_add_test(cdl_diagnostic_kinds_tests SOURCES diagnostic_kinds_test.cpp LIBS cohort::cdl)

# cdlc as a tool: exit statuses, -o and --depfile, and --dot rendered by Graphviz.
find_program(COHORT_DOT_EXECUTABLE dot REQUIRED)
add_test(NAME cdlc_tool::exit_statuses_outputs_and_a_dot_graph_graphviz_renders
  COMMAND ${CMAKE_COMMAND}
    -D CDLC=$<TARGET_FILE:cdlc>
    -D DOT=${COHORT_DOT_EXECUTABLE}
    -D SCOUTS=${PROJECT_SOURCE_DIR}/robots/scouts.cdl
    -D BAD=${CMAKE_CURRENT_SOURCE_DIR}/tool/bad_team.cdl
    -D OUT=${CMAKE_CURRENT_BINARY_DIR}/tool
    -P ${CMAKE_CURRENT_SOURCE_DIR}/tool/check_cdlc.cmake)
