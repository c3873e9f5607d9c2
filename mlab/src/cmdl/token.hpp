#pragma once
// The tokens of CMDL text: bare words (keywords, names, numbers, step labels such as
// "2a."), quoted strings, unit names in angle brackets, the punctuation of NEW-ROBOT's
// parameter list and of "COMMAND LIST:", and the end of the text.

#include <cstddef>
#include <string_view>

namespace cohort::mlab::cmdl {

enum class TokenType { word, quoted, angle, open_paren, close_paren, comma, equals, colon, end };

struct Token {
  TokenType type = TokenType::end;
  std::string_view text;       // A word as written; a quoted string or angle name without its delimiters.
  int line = 1;                // 1-based, where the token starts.
  int column = 1;              // 1-based byte column.
  std::size_t offset = 0;      // Byte offset of its first character in the text.
  int length = 0;              // Bytes in the source, delimiters included.
  bool first_on_line = false;  // Nothing but blanks and comments before it on its line.
  bool unterminated = false;   // A quoted string or angle name whose closing '"' or '>' is missing.
};

}  // namespace cohort::mlab::cmdl
