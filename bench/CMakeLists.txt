# Benchmarks print numbers; they are built with the project but never run as tests.
# Run them from a release build:  ./build/release/bench/runtime_bench
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE cohort::runtime benchmark::benchmark benchmark::benchmark_main)
cohort_set_warnings(runtime_bench)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE cohort::sim benchmark::benchmark benchmark::benchmark_main)
cohort_set_warnings(sim_bench)

add_executable(cnl_bench cnl_bench.cpp)
target_link_libraries(cnl_bench PRIVATE cohort::cnl formation_robot_controller)
target_compile_definitions(cnl_bench PRIVATE COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
cohort_set_warnings(cnl_bench)

add_executable(cdl_bench cdl_bench.cpp)
target_link_libraries(cdl_bench PRIVATE cohort::cdl cohort::cnl)
target_compile_definitions(cdl_bench PRIVATE COHORT_CDL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cdl/lib"
                                             COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
cohort_set_warnings(cdl_bench)

add_executable(console_bench console_bench.cpp)
target_link_libraries(console_bench PRIVATE cohort::console benchmark::benchmark)
cohort_set_warnings(console_bench)

# The latency lesson's picture (bench/latency_lesson.sh draws it with this).
add_executable(latency_plot latency_plot.cpp)
target_link_libraries(latency_plot PRIVATE PkgConfig::CAIRO)
cohort_set_warnings(latency_plot)
