# libFuzzer targets, built only with -DCOHORT_BUILD_FUZZERS=ON and clang (see README.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COHORT_BUILD_FUZZERS needs clang (CXX=clang++): libFuzzer ships with clang")
endif()

set(COHORT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The fuzzer is built from the parser's own sources, so that all of them are
# instrumented for coverage and the sanitizers, and nothing else of cohort_sim is needed.
# The list comes from cohort_sim itself and cannot drift from it.
get_target_property(cohort_sim_sources cohort_sim SOURCES)
set(odl_sources ${cohort_sim_sources})
list(FILTER odl_sources INCLUDE REGEX "^src/odl/")
list(TRANSFORM odl_sources PREPEND "${PROJECT_SOURCE_DIR}/sim/")

add_executable(odl_fuzz odl_fuzz.cpp ${odl_sources} ${PROJECT_SOURCE_DIR}/runtime/src/common/diagnostic.cpp)
target_include_directories(odl_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/sim/include ${PROJECT_SOURCE_DIR}/sim/src ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(odl_fuzz PRIVATE Eigen3::Eigen)
target_compile_options(odl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  # Fuzzing unoptimised code wastes most of the run.
  target_compile_options(odl_fuzz PRIVATE -O2 -g)
endif()
target_link_options(odl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(odl_fuzz)
