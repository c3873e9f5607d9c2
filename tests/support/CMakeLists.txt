# cohort::support: diagnostics, files and sources, numbers, quoting, words.
cohort_add_test(support_tests SOURCES diagnostic_test.cpp source_loader_test.cpp parse_number_test.cpp
                format_test.cpp text_test.cpp LIBS cohort::support)
