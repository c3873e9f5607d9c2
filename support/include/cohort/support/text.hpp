#pragma once
/// Words compared and written the way Cohort's languages need: ASCII case folding for
/// keywords that any case may spell (CMDL, ODL, personality files), and lists of words
/// for messages.

#include <span>
#include <string>
#include <string_view>

namespace cohort::support {

/// True when `a` and `b` are the same text but for the case of ASCII letters.
bool same_text_ignoring_case(std::string_view a, std::string_view b);

/// `text` with its ASCII letters in upper case.
std::string upper_text(std::string_view text);
/// `text` with its ASCII letters in lower case.
std::string lower_text(std::string_view text);

/// The words separated by ", ", the last two by " <conjunction> " when one is given:
/// listed({"a", "b", "c"}, "or") is "a, b or c"; listed({"a", "b"}, "") is "a, b".
std::string listed(std::span<const std::string_view> words, std::string_view conjunction);

}  // namespace cohort::support
