# cohort_set_warnings(<target>): the project's warning set, errors on in CI builds.
option(COHORT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

function(cohort_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wimplicit-fallthrough
    # GCC 12 at -O3 reports false -Wrestrict overlaps inside libstdc++'s std::string
    # (GCC bug 105329); the warning says nothing about our code.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(COHORT_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
