#pragma once
/// The console's access token: what every control needs when the console listens on
/// more than this machine (`--token T`, or one made at start and printed).

#include <string>
#include <string_view>

namespace cohort::console {

/// A fresh token: 32 hexadecimal digits (128 bits) from the system's random source.
std::string generate_token();

/// True when `token` can be a console token: 8 to 256 characters, each a letter, a
/// digit or one of `-._~` (it travels unescaped in a URL and a cookie). Otherwise
/// false with the reason in `error`.
bool is_valid_token(std::string_view token, std::string* error);

/// Compares in time that depends on the lengths only, not on where they differ.
bool token_matches(std::string_view given, std::string_view expected);

}  // namespace cohort::console
