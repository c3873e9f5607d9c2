# libFuzzer targets, built only with -DCOHORT_BUILD_FUZZERS=ON and clang (see README.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "COHORT_BUILD_FUZZERS needs clang (CXX=clang++): libFuzzer ships with clang")
endif()

set(COHORT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The fuzzer is built from the ODL library's own sources, so that all of them are
# instrumented for coverage and the sanitizers. The list comes from cohort_odl itself
# and cannot drift from it.
get_target_property(odl_sources cohort_odl SOURCES)
list(TRANSFORM odl_sources PREPEND "${PROJECT_SOURCE_DIR}/odl/")
# cohort_support's sources (diagnostics, files, numbers), which every fuzzer uses.
get_target_property(support_sources cohort_support SOURCES)
list(TRANSFORM support_sources PREPEND "${PROJECT_SOURCE_DIR}/support/")

add_executable(odl_fuzz odl_fuzz.cpp ${odl_sources} ${support_sources})
target_include_directories(odl_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/odl/include ${PROJECT_SOURCE_DIR}/odl/src ${PROJECT_SOURCE_DIR}/runtime/include
  ${PROJECT_SOURCE_DIR}/support/include ${PROJECT_BINARY_DIR}/support/include)
target_link_libraries(odl_fuzz PRIVATE Eigen3::Eigen)
target_compile_options(odl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  # Fuzzing unoptimised code wastes most of the run.
  target_compile_options(odl_fuzz PRIVATE -O2 -g)
endif()
target_link_options(odl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(odl_fuzz)

# cnlc's load, parse, check and emit on any main file, with the behavior library read
# from cnl/lib at start and served from memory. Built from cohort_cnl's own sources.
get_target_property(cohort_cnl_sources cohort_cnl SOURCES)
list(TRANSFORM cohort_cnl_sources PREPEND "${PROJECT_SOURCE_DIR}/cnl/")
add_executable(cnl_fuzz cnl_fuzz.cpp ${cohort_cnl_sources} ${support_sources})
target_include_directories(cnl_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/cnl/include ${PROJECT_SOURCE_DIR}/cnl/src ${PROJECT_SOURCE_DIR}/support/include
  ${PROJECT_BINARY_DIR}/support/include)
target_compile_definitions(cnl_fuzz PRIVATE COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib")
target_compile_options(cnl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(cnl_fuzz PRIVATE -O2 -g)
endif()
target_link_options(cnl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(cnl_fuzz)

# cdlc's load, parse and elaborate on any main file, with the CDL library (cdl/lib, and
# the golden files' golden_arch.cdl) and the CNL library (cnl/lib) read at start and
# served from memory; every accepted binding's network must compile with cnlc. Built
# from cohort_cdl's and cohort_cnl's own sources (and the mission module's table of
# mission commands, which the elaborator reads).
get_target_property(cohort_cdl_sources cohort_cdl SOURCES)
list(TRANSFORM cohort_cdl_sources PREPEND "${PROJECT_SOURCE_DIR}/cdl/")
add_executable(cdl_fuzz cdl_fuzz.cpp ${cohort_cdl_sources} ${cohort_cnl_sources}
  ${PROJECT_SOURCE_DIR}/mission/src/mission_command.cpp ${support_sources})
target_include_directories(cdl_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/cdl/include ${PROJECT_SOURCE_DIR}/cdl/src
  ${PROJECT_SOURCE_DIR}/cnl/include ${PROJECT_SOURCE_DIR}/cnl/src ${PROJECT_SOURCE_DIR}/support/include
  ${PROJECT_SOURCE_DIR}/mission/include ${PROJECT_BINARY_DIR}/support/include)
target_compile_definitions(cdl_fuzz PRIVATE COHORT_CDL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cdl/lib"
  COHORT_CNL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/cnl/lib"
  COHORT_CDL_GOLDEN_ARCH="${PROJECT_SOURCE_DIR}/tests/cdl/testdata/golden_arch.cdl")
target_compile_options(cdl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(cdl_fuzz PRIVATE -O2 -g)
endif()
target_link_options(cdl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(cdl_fuzz)

# mlab's CMDL parser and make_plan on any script, the overlay (the golden files'
# world.ovl) served from memory, and describe_plan on every plan. Built from
# cohort_mlab's CMDL sources, the ODL library and the runtime and support files they
# use.
get_target_property(cohort_mlab_sources cohort_mlab SOURCES)
set(cmdl_sources ${cohort_mlab_sources})
# (check_mission checks operator scripts too: the operator sources and the personality.)
list(FILTER cmdl_sources INCLUDE REGEX "^src/(cmdl|plan|operator)/|^src/tools/check_mission")
list(TRANSFORM cmdl_sources PREPEND "${PROJECT_SOURCE_DIR}/mlab/")
add_executable(cmdl_fuzz cmdl_fuzz.cpp ${cmdl_sources} ${odl_sources}
  ${PROJECT_SOURCE_DIR}/runtime/src/formation/shape.cpp ${PROJECT_SOURCE_DIR}/runtime/src/formation/stations.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/params/personality.cpp ${PROJECT_SOURCE_DIR}/runtime/src/params/parameter_store.cpp
  ${PROJECT_SOURCE_DIR}/mission/src/mission_command.cpp ${support_sources})
target_include_directories(cmdl_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/mlab/include ${PROJECT_SOURCE_DIR}/mlab/src
  ${PROJECT_SOURCE_DIR}/odl/include ${PROJECT_SOURCE_DIR}/odl/src
  ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/lcmtypes/include ${PROJECT_SOURCE_DIR}/mission/include
  ${PROJECT_SOURCE_DIR}/support/include ${PROJECT_BINARY_DIR}/support/include)
target_compile_definitions(cmdl_fuzz PRIVATE
  COHORT_CMDL_FUZZ_OVERLAY="${PROJECT_SOURCE_DIR}/tests/mlab/testdata/cmdl/world.ovl")
target_link_libraries(cmdl_fuzz PRIVATE Eigen3::Eigen)
target_compile_options(cmdl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(cmdl_fuzz PRIVATE -O2 -g)
endif()
target_link_options(cmdl_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(cmdl_fuzz)

# Operator scripts and actions (mlab run --operator, mlab send): the words, the lines,
# the catalogue. Built from the mlab operator sources that read text (not the check
# against a mission, which needs a plan).
set(operator_sources ${cohort_mlab_sources})
list(FILTER operator_sources INCLUDE REGEX "^src/operator/(diagnostic_kinds|operator_words|operator_action|operator_script)\\.cpp$")
list(TRANSFORM operator_sources PREPEND "${PROJECT_SOURCE_DIR}/mlab/")
add_executable(operator_fuzz operator_fuzz.cpp ${operator_sources} ${support_sources})
target_include_directories(operator_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/mlab/include ${PROJECT_SOURCE_DIR}/mlab/src ${PROJECT_SOURCE_DIR}/runtime/include
  ${PROJECT_SOURCE_DIR}/mission/include ${PROJECT_SOURCE_DIR}/lcmtypes/include ${PROJECT_SOURCE_DIR}/support/include
  ${PROJECT_BINARY_DIR}/support/include)
target_link_libraries(operator_fuzz PRIVATE Eigen3::Eigen)
target_compile_options(operator_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(operator_fuzz PRIVATE -O2 -g)
endif()
target_link_options(operator_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(operator_fuzz)

# The Formation Expert's rule bases (mlab advise --rules): the words, the grammar, the
# catalogue, and every expression evaluated. Built from the mlab advise sources that read
# text (not the legs, which need a plan and a world).
set(rules_sources ${cohort_mlab_sources})
list(FILTER rules_sources INCLUDE REGEX "^src/advise/(diagnostic_kinds|rule_lexer|rule_parser|evaluate)\\.cpp$")
list(TRANSFORM rules_sources PREPEND "${PROJECT_SOURCE_DIR}/mlab/")
add_executable(rules_fuzz rules_fuzz.cpp ${rules_sources} ${PROJECT_SOURCE_DIR}/runtime/src/formation/shape.cpp
  ${support_sources})
target_include_directories(rules_fuzz PRIVATE
  ${PROJECT_SOURCE_DIR}/mlab/include ${PROJECT_SOURCE_DIR}/mlab/src ${PROJECT_SOURCE_DIR}/runtime/include
  ${PROJECT_SOURCE_DIR}/support/include ${PROJECT_BINARY_DIR}/support/include)
target_compile_options(rules_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(rules_fuzz PRIVATE -O2 -g)
endif()
target_link_options(rules_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(rules_fuzz)

# The Nomad codec: the packet decoder, requests and the State on any line, and the
# host's client given the bytes as a reply. Built from cohort_hw's codec sources.
set(nomad_codec_sources src/nomad/protocol.cpp src/nomad/packet.cpp src/nomad/state.cpp src/nomad/request.cpp
  src/nomad/client.cpp)
list(TRANSFORM nomad_codec_sources PREPEND "${PROJECT_SOURCE_DIR}/hw/")
add_executable(nomad_fuzz nomad_fuzz.cpp ${nomad_codec_sources})
target_include_directories(nomad_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/hw/include)
target_compile_options(nomad_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(nomad_fuzz PRIVATE -O2 -g)
endif()
target_link_options(nomad_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(nomad_fuzz)

# The Cognachrome frame decoder on any bytes. Built from its one source.
add_executable(cognachrome_fuzz cognachrome_fuzz.cpp ${PROJECT_SOURCE_DIR}/hw/src/cognachrome/frame.cpp)
target_include_directories(cognachrome_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/hw/include)
target_compile_options(cognachrome_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(cognachrome_fuzz PRIVATE -O2 -g)
endif()
target_link_options(cognachrome_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(cognachrome_fuzz)

# Every LCM message type's decoder (lcm-gen's, hardened: cmake/CohortLcmHarden.cmake),
# the runtime's checks of what arrives, and its conversions. Built from the sources of
# cohort_runtime_lcm that do this; the generated headers come from cohort::lcmtypes.
# The team key's Verifier and mac too (libsodium's HMAC, not instrumented).
add_executable(lcm_fuzz lcm_fuzz.cpp ${PROJECT_SOURCE_DIR}/runtime/src/lcm/convert.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/lcm/message_check.cpp ${PROJECT_SOURCE_DIR}/runtime/src/lcm/verifier.cpp
  ${PROJECT_SOURCE_DIR}/runtime/src/lcm/command_mac.cpp)
target_include_directories(lcm_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/src/lcm)
target_link_libraries(lcm_fuzz PRIVATE cohort::lcmtypes cohort::mission cohort::support Eigen3::Eigen
                      PkgConfig::SODIUM)
target_compile_options(lcm_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  target_compile_options(lcm_fuzz PRIVATE -O2 -g)
endif()
target_link_options(lcm_fuzz PRIVATE ${COHORT_FUZZ_FLAGS})
cohort_set_warnings(lcm_fuzz)
