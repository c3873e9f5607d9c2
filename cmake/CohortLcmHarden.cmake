# Run as `cmake -DOUTPUT_DIR=<dir> -P CohortLcmHarden.cmake` after lcm-gen: bounds the
# lengths that lcm-gen's C++ decoders read off the wire before they use them.
#
# LCM 1.3's decoders trust a message's counts and string lengths. A message whose type
# hash is right but whose counts were changed made them throw out of LCM's dispatch
# (std::length_error: a negative count given to resize, or a string of length 0 read as
# one of SIZE_MAX), or allocate and construct billions of elements. Every element on the
# wire takes at least one byte, and a string at least its terminating NUL, so:
#   - before `this->X.resize(this->N);` the decoder returns -1 unless 0 <= N <= the
#     bytes left;
#   - a string length is refused unless 1 <= length <= the bytes left.
# Then a decoder only ever returns -1 on a bad message (the callers count it as
# malformed). The script fails if the headers have a resize or a length check it does
# not know, so a different lcm-gen cannot slip past it.
if(NOT OUTPUT_DIR)
  message(FATAL_ERROR "CohortLcmHarden: OUTPUT_DIR is not set")
endif()
file(GLOB_RECURSE headers "${OUTPUT_DIR}/*.hpp")
foreach(header IN LISTS headers)
  file(READ "${header}" text)
  if(text MATCHES "COHORT-HARDENED")
    continue()
  endif()
  string(REGEX REPLACE
    "([ \t]*)this->([A-Za-z_][A-Za-z0-9_]*)\\.resize\\(this->([A-Za-z_][A-Za-z0-9_]*)\\);"
    "\\1if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;\n\\1this->\\2.resize(this->\\3);"
    text "${text}")
  string(REGEX REPLACE
    "if\\((__[A-Za-z0-9_]*len_*) > maxlen - pos\\) return -1;"
    "if(\\1 < 1 || \\1 > maxlen - pos) return -1;"
    text "${text}")
  # What is left unbounded would be a form this script does not know. (Semicolons
  # would split the matches into list elements: count on a copy without them.)
  string(REPLACE ";" "@" plain "${text}")
  string(REGEX MATCHALL "\\.resize\\(" resizes "${plain}")
  string(REGEX MATCHALL "> maxlen - pos\\) return -1@\n[ \t]*this->[A-Za-z0-9_]*\\.resize\\(" bounded "${plain}")
  string(REGEX MATCHALL "_len_* > maxlen - pos\\)" length_checks "${plain}")
  string(REGEX MATCHALL "_len_* < 1 [|][|] __[A-Za-z0-9_]*_len_* > maxlen - pos\\)" bounded_lengths "${plain}")
  list(LENGTH resizes n_resizes)
  list(LENGTH bounded n_bounded)
  list(LENGTH length_checks n_checks)
  list(LENGTH bounded_lengths n_bounded_lengths)
  if(NOT n_resizes EQUAL n_bounded OR NOT n_checks EQUAL n_bounded_lengths)
    message(FATAL_ERROR "CohortLcmHarden: ${header}: a resize or a length check of a form it does not know "
                        "(${n_bounded} of ${n_resizes} resizes, ${n_bounded_lengths} of ${n_checks} lengths bounded)")
  endif()
  file(WRITE "${header}" "// COHORT-HARDENED: lengths bounded by cmake/CohortLcmHarden.cmake\n${text}")
endforeach()
