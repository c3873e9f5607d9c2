#pragma once
// The tokens of CNL outside its C++ sections.

#include <string>

namespace cohort::cnl {

enum class TokenKind {
  identifier,  // Names and keywords: letters, digits and '_', not starting with a digit.
  number,      // 5, -1.5, 1e-6
  string,      // "..." (no escapes but \" and \\)
  constant,    // {C++ expression}: `text` is what is between the braces
  semicolon,
  equals,
  comma,
  left_bracket,
  right_bracket,
  end,     // End of the file.
  invalid  // A character CNL has no use for (already reported).
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string text;
  double number = 0.0;
  int line = 1;
  int column = 1;
};

const char* describe(TokenKind kind);

}  // namespace cohort::cnl
