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
#   - a string length is refused unless 1 <= length <= the bytes left, and the string
#     unless it is a C string: no NUL but the one it ends in.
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
    "if(\\1 < 1 || \\1 > maxlen - pos || !cohort_lcm_c_string(((const char*)buf) + offset + pos, \\1)) return -1;"
    text "${text}")
  # What is left unbounded would be a form this script does not know. (Semicolons
  # would split the matches into list elements: count on a copy without them.)
  string(REPLACE ";" "@" plain "${text}")
  string(REGEX MATCHALL "\\.resize\\(" resizes "${plain}")
  string(REGEX MATCHALL "> maxlen - pos\\) return -1@\n[ \t]*this->[A-Za-z0-9_]*\\.resize\\(" bounded "${plain}")
  # A length check of lcm-gen's own form left is one the rewrite did not match.
  string(REGEX MATCHALL "_len_* > maxlen - pos\\)" unchecked_lengths "${plain}")
  list(LENGTH resizes n_resizes)
  list(LENGTH bounded n_bounded)
  list(LENGTH unchecked_lengths n_unchecked)
  if(NOT n_resizes EQUAL n_bounded OR NOT n_unchecked EQUAL 0)
    message(FATAL_ERROR "CohortLcmHarden: ${header}: a resize or a length check of a form it does not know "
                        "(${n_bounded} of ${n_resizes} resizes bounded, ${n_unchecked} string lengths not)")
  endif()
  # The string check, once in every header (the guard keeps it to one definition).
  set(c_string_check [=[
#ifndef COHORT_LCM_C_STRING
#define COHORT_LCM_C_STRING
// COHORT-HARDENED (cmake/CohortLcmHarden.cmake): a string on the wire is a C string,
// its `length` bytes ending in the one NUL. One with a NUL inside would decode to a
// std::string that encodes shorter than getEncodedSize() says.
inline bool cohort_lcm_c_string(const char* bytes, int length) {
    for (int i = 0; i + 1 < length; ++i)
        if (bytes[i] == '\0') return false;
    return bytes[length - 1] == '\0';
}
#endif
]=])
  string(REPLACE "#include <lcm/lcm_coretypes.h>" "#include <lcm/lcm_coretypes.h>\n${c_string_check}" text "${text}")
  if(NOT text MATCHES "COHORT_LCM_C_STRING")
    message(FATAL_ERROR "CohortLcmHarden: ${header}: no #include <lcm/lcm_coretypes.h> to put the string check after")
  endif()
  file(WRITE "${header}" "// COHORT-HARDENED: lengths bounded by cmake/CohortLcmHarden.cmake\n${text}")
endforeach()
