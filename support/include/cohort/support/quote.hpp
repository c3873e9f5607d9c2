#pragma once
/// Text quoted for a message or for the text of another language: what the parsers
/// show of a byte or a token, and strings escaped for a C-like string literal (C++,
/// CNL, Graphviz).

#include <string>
#include <string_view>

namespace cohort::support {

/// A byte for a message: "'x'" when printable ASCII, else its code ("0x09", "0xc3").
std::string shown_byte(char c);

/// A token's text for a message, cut to its first 40 characters and "..." when longer.
std::string shortened(std::string_view text);

/// `text` as a C-like string literal: between double quotes, with a backslash before
/// each '"' and '\\' ("say \"hi\"" for say "hi").
std::string double_quoted(std::string_view text);

}  // namespace cohort::support
