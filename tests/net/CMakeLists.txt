# A team across hosts: network namespaces made by the test itself (root; label netns).
cohort_add_test(net_namespace_tests SOURCES netns_test.cpp LIBS LABELS netns
                SKIP_REGEX "skipped: the namespace test needs ")
target_compile_definitions(net_namespace_tests PRIVATE COHORT_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                           MLAB_PATH="$<TARGET_FILE:mlab>" SCOUTS_PATH="$<TARGET_FILE:scouts>"
                           SIMSERVER_PATH="$<TARGET_FILE:simserver>")
add_dependencies(net_namespace_tests mlab scouts simserver)
