cmake_minimum_required(VERSION 3.25)
project(Cohort VERSION 0.1.0 LANGUAGES CXX)

# Tests and benchmarks are built only when Cohort is the top-level project.
option(COHORT_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(COHORT_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ${PROJECT_IS_TOP_LEVEL})
option(COHORT_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(COHORT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# The original MissionLab mission files Cohort must read as they are; tests use them
# when present (they are not part of this repository).
set(COHORT_CORPUS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/corpus/missionlab"
    CACHE PATH "Folder of the original MissionLab mission files (mlab-2.0_demos, ...)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CohortFloatingPoint)
add_compile_options(${COHORT_FLOATING_POINT_OPTIONS})
include(CohortWarnings)
include(CohortLcm)
include(CohortCnl)
include(CohortCdl)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)
# The team key's HMAC (crypto_auth): docs/security.md.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(box2d REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(CLI11 2 REQUIRED CONFIG)
# The web console: Boost.Beast (header-only) for HTTP and WebSocket, nlohmann's JSON.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(support)
add_subdirectory(mission)
add_subdirectory(lcmtypes)
add_subdirectory(runtime)
add_subdirectory(cnl)
add_subdirectory(cdl)
add_subdirectory(robots)
add_subdirectory(body)
add_subdirectory(odl)
add_subdirectory(render)
add_subdirectory(hw)
add_subdirectory(sim)
add_subdirectory(mlab)
add_subdirectory(console)

include(CohortPackage)

if(COHORT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(COHORT_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(COHORT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(COHORT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
