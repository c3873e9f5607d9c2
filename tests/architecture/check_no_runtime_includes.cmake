# Fails when a file under cnl/ or cdl/ includes a cohort/runtime header: the compilers
# link cohort::support, not the runtime. The CNL library's .cnl files (their C++ bodies
# call the runtime) are left out, and so are the strings the emitter writes into the
# generated C++, which are not #include lines of the file itself.
# -D ROOT=<Cohort's source tree>
set(offenders "")
foreach(module IN ITEMS cnl cdl)
  file(GLOB_RECURSE files LIST_DIRECTORIES false "${ROOT}/${module}/*")
  foreach(file IN LISTS files)
    if(file MATCHES "^${ROOT}/cnl/lib/.*\\.cnl$")
      continue()
    endif()
    file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]cohort/runtime/")
    foreach(line IN LISTS lines)
      string(REPLACE "${ROOT}/" "" shown "${file}")
      list(APPEND offenders "${shown}: ${line}")
    endforeach()
  endforeach()
endforeach()
if(offenders)
  list(JOIN offenders "\n" text)
  message(FATAL_ERROR "cnl/ and cdl/ may not include runtime headers:\n${text}")
endif()
message(STATUS "no file under cnl/ or cdl/ includes a cohort/runtime header")
