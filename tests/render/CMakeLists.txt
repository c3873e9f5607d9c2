# Tests of pictures of runs: the run record, scale bar, colours, the drawn picture.
cohort_add_test(render_tests CORPUS SOURCES record_test.cpp scale_bar_test.cpp colour_test.cpp picture_test.cpp
                LIBS cohort::render PkgConfig::CAIRO)
