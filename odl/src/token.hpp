#pragma once
// The tokens of ODL text: bare words (keywords, names, numbers), quoted names, the
// colon of "CONTROL MEASURES:", and the end of the text.

#include <string_view>

namespace cohort::odl {

enum class TokenType { word, quoted, colon, end };

struct Token {
  TokenType type = TokenType::end;
  std::string_view text;       // A word as written; a quoted name without its quotes.
  int line = 1;                // 1-based, where the token starts.
  int column = 1;              // 1-based byte column.
  int length = 0;              // Bytes in the source, quotes included.
  bool first_on_line = false;  // Nothing but blanks and comments before it on its line.
  bool unterminated = false;   // A quoted name whose closing quote is missing.
};

}  // namespace cohort::odl
