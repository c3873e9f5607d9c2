# Tests of pictures of runs: the run record, scale bar, colours, the drawn picture.
cohort_add_test(render_tests SOURCES record_test.cpp scale_bar_test.cpp colour_test.cpp picture_test.cpp
                LIBS cohort::render PkgConfig::CAIRO)
target_compile_definitions(render_tests PRIVATE COHORT_CORPUS_DIR="${COHORT_CORPUS_DIR}")
