# cohort_lcm_generate: C++ headers from LCM type definitions, generated at build time
# by lcm-gen, as a library target to link (in the manner of LCM's lcm_wrap_types).
#
#   cohort_lcm_generate(<target>
#     FILES <a.lcm> [<b.lcm> ...]   type definitions; relative paths are taken from
#                                   the current source directory
#     [OUTPUT_DIR <dir>]            where the headers go (the include root);
#                                   default ${CMAKE_CURRENT_BINARY_DIR}/<target>_lcmgen
#     [HEADERS_VAR <variable>])     set in the caller's scope to the generated headers
#
# Defines
#   <target>           an INTERFACE library: OUTPUT_DIR as a SYSTEM include directory
#                      (lcm-gen's code is not held to the project's warnings), and
#                      PkgConfig::LCM; it needs C++11 (lcm-gen --cpp-std c++11).
#   <target>_generate  the custom target that runs lcm-gen. <target> depends on it, and
#                      dependencies of an INTERFACE library pass to whatever links it,
#                      so a consumer compiles only once the headers exist.
#
# The decoders lcm-gen writes are then hardened (CohortLcmHarden.cmake): a count or a
# string length the message cannot hold makes decode() return -1 instead of throwing
# or allocating what the count says.
#
# lcm-gen writes the type `struct t` of `package a.b;` to <OUTPUT_DIR>/a/b/t.hpp
# (included as "a/b/t.hpp"). The function reads every file at configure time for its
# package and struct names to know those outputs, and makes the files configure
# dependencies, so a struct added to a file re-runs CMake. The headers are regenerated
# when any of the files or lcm-gen itself changes.
#
# Needs LCM_GEN_EXECUTABLE (find_program(LCM_GEN_EXECUTABLE lcm-gen)) and the imported
# target PkgConfig::LCM (pkg_check_modules(LCM IMPORTED_TARGET lcm)) before the call.

set(_COHORT_LCM_HARDEN "${CMAKE_CURRENT_LIST_DIR}/CohortLcmHarden.cmake")

# _cohort_lcm_outputs(<file> <output_dir> <out_var>): the headers lcm-gen makes of <file>.
function(_cohort_lcm_outputs file output_dir out_var)
  file(READ "${file}" text)
  # Comments may mention `struct` or `package`: drop them before matching.
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" " " text "${text}")
  string(REGEX REPLACE "//[^\n]*" " " text "${text}")
  # A leading blank lets a keyword at the very start match the word-boundary class.
  set(text " ${text}")

  set(package_dir "")
  string(REGEX MATCH "[^A-Za-z0-9_]package[ \t\r\n]+([A-Za-z0-9_.]+)[ \t\r\n]*;" match "${text}")
  if(match)
    string(REPLACE "." "/" package_dir "${CMAKE_MATCH_1}")
    set(package_dir "${package_dir}/")
  endif()

  string(REGEX MATCHALL "[^A-Za-z0-9_]struct[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*" structs "${text}")
  if(NOT structs)
    message(FATAL_ERROR "cohort_lcm_generate: ${file} declares no struct")
  endif()
  set(headers "")
  foreach(decl IN LISTS structs)
    string(REGEX REPLACE ".*struct[ \t\r\n]+" "" name "${decl}")
    list(APPEND headers "${output_dir}/${package_dir}${name}.hpp")
  endforeach()
  set(${out_var} "${headers}" PARENT_SCOPE)
endfunction()

function(cohort_lcm_generate target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "OUTPUT_DIR;HEADERS_VAR" "FILES")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cohort_lcm_generate(${target}): unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_FILES)
    message(FATAL_ERROR "cohort_lcm_generate(${target}): FILES is empty: name at least one .lcm file")
  endif()
  if(NOT LCM_GEN_EXECUTABLE)
    message(FATAL_ERROR "cohort_lcm_generate(${target}): LCM_GEN_EXECUTABLE is not set: call find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED) first")
  endif()
  if(NOT TARGET PkgConfig::LCM)
    message(FATAL_ERROR "cohort_lcm_generate(${target}): PkgConfig::LCM is not defined: call pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm) first")
  endif()

  set(output_dir "${ARG_OUTPUT_DIR}")
  if(NOT output_dir)
    set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_lcmgen")
  endif()
  cmake_path(ABSOLUTE_PATH output_dir BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" NORMALIZE)

  set(files "")
  set(headers "")
  foreach(file IN LISTS ARG_FILES)
    cmake_path(ABSOLUTE_PATH file BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE)
    if(NOT EXISTS "${file}")
      message(FATAL_ERROR "cohort_lcm_generate(${target}): no such file: ${file}")
    endif()
    _cohort_lcm_outputs("${file}" "${output_dir}" file_headers)
    list(APPEND files "${file}")
    list(APPEND headers ${file_headers})
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${files})

  add_custom_command(
    OUTPUT ${headers}
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${output_dir}"
    COMMAND "${LCM_GEN_EXECUTABLE}" --cpp --cpp-std c++11 --cpp-hpath "${output_dir}" ${files}
    COMMAND "${CMAKE_COMMAND}" "-DOUTPUT_DIR=${output_dir}" -P "${_COHORT_LCM_HARDEN}"
    DEPENDS ${files} "${LCM_GEN_EXECUTABLE}" "${_COHORT_LCM_HARDEN}"
    COMMENT "lcm-gen: C++ headers of ${target}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${headers})

  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} SYSTEM INTERFACE "$<BUILD_INTERFACE:${output_dir}>"
                             "$<INSTALL_INTERFACE:include>")
  target_link_libraries(${target} INTERFACE PkgConfig::LCM)
  target_compile_features(${target} INTERFACE cxx_std_11)

  if(ARG_HEADERS_VAR)
    set(${ARG_HEADERS_VAR} "${headers}" PARENT_SCOPE)
  endif()
endfunction()
