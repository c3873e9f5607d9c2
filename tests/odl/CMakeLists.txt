# Tests of ODL overlays: the parser, its diagnostics (golden files), the corpus, the checker.
cohort_add_test(odl_tests CORPUS SOURCES parser_test.cpp corpus_test.cpp golden_test.cpp check_test.cpp
                LIBS cohort::odl)
target_compile_definitions(odl_tests PRIVATE COHORT_ODL_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
# The overlay checker on its own, for testdata/regenerate.sh.
add_executable(odl_check check_main.cpp)
target_link_libraries(odl_check PRIVATE cohort::odl)
cohort_set_warnings(odl_check)
