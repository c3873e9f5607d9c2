# cohort::support: what every Cohort tool and library shares: diagnostics and their
# kinds, reading files and sources, numbers read and written, text quoted for messages,
# words compared in any case and listed,
# the project's version; and cohort::command_line, the tools' command lines on CLI11.
add_library(cohort_support STATIC
  src/diagnostic.cpp
  src/read_file.cpp
  src/source_loader.cpp
  src/path.cpp
  src/parse_number.cpp
  src/format_number.cpp
  src/quote.cpp
  src/text.cpp
  src/stop_with_parent.cpp
)
add_library(cohort::support ALIAS cohort_support)
# cohort/support/version.hpp: the project's version, in one place for every tool.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/cohort/support/version.hpp @ONLY)
target_include_directories(cohort_support PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(cohort_support PUBLIC cxx_std_20)
cohort_set_warnings(cohort_support)

# cohort::command_line: what a tool's main file links to read its command line
# (cohort/support/command_line.hpp, on CLI11). Header-only; only main files use it.
add_library(cohort_command_line INTERFACE)
add_library(cohort::command_line ALIAS cohort_command_line)
target_link_libraries(cohort_command_line INTERFACE cohort::support CLI11::CLI11)

set_target_properties(cohort_support PROPERTIES EXPORT_NAME support)
install(TARGETS cohort_support EXPORT CohortTargets ARCHIVE DESTINATION lib)
# command_line.hpp is for Cohort's own tools (it needs CLI11); robot executables get
# their command line compiled in cohort_runtime_lcm.
install(DIRECTORY include/ DESTINATION include PATTERN command_line.hpp EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/cohort/support/version.hpp DESTINATION include/cohort/support)
