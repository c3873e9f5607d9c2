# cohort::support: what every Cohort tool and library shares: diagnostics and their
# kinds, reading files and sources, numbers read and written, text quoted for messages.
add_library(cohort_support STATIC
  src/diagnostic.cpp
  src/read_file.cpp
  src/source_loader.cpp
  src/path.cpp
  src/parse_number.cpp
  src/format_number.cpp
  src/quote.cpp
)
add_library(cohort::support ALIAS cohort_support)
target_include_directories(cohort_support PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(cohort_support PUBLIC cxx_std_20)
cohort_set_warnings(cohort_support)

set_target_properties(cohort_support PROPERTIES EXPORT_NAME support)
install(TARGETS cohort_support EXPORT CohortTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
