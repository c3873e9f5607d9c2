# The golden files (testdata/, scripts/regen-cdl-golden): every fail_*.cdl with cdlc's
# whole stderr, every ok_*.cdl with its --dump-cnl output, which cnlc must accept.
cohort_add_test(cdl_golden_tests SOURCES golden_test.cpp LIBS cohort::cdl cohort::cnl)
target_compile_definitions(cdl_golden_tests PRIVATE
  COHORT_CDL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
  COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
# The catalogue of cdlc's diagnostics, and the kinds no golden file can show.
cohort_add_test(cdl_diagnostic_kinds_tests SOURCES diagnostic_kinds_test.cpp LIBS cohort::cdl)
