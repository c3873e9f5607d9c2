#pragma once
// The tokens of CDL.

#include <string>

namespace cohort::cdl {

enum class TokenKind {
  identifier,  // names and keywords
  number,
  string,      // "..."
  left_paren,
  right_paren,
  left_brace,
  right_brace,
  comma,
  colon,
  semicolon,
  equals,
  arrow,  // ->
  caret,  // ^
  star,   // *
  dot,
  at,     // @ (architecture libraries: a sensor)
  constant,  // {C++} in architecture libraries (after '=' in an implementation input)
  end,
  invalid,
};

struct Token {
  TokenKind kind = TokenKind::end;
  std::string text;
  double number = 0.0;
  int line = 1;
  int column = 1;
};

const char* describe(TokenKind kind);

}  // namespace cohort::cdl
