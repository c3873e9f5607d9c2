#pragma once
// The CDL lexer: tokens with line and column, `--` comments.

#include "cohort/support/diagnostic.hpp"
#include "token.hpp"

#include <string_view>

namespace cohort::cdl {

class Lexer {
 public:
  Lexer(std::string_view text, std::string_view file, support::Diagnostics& diagnostics);
  /// The next token; TokenKind::end at the end, ever after.
  Token next();
  /// The rest of a `{C++}` constant whose '{' (at line, column) was the last token
  /// read: the C++ up to the matching '}'.
  Token constant(int line, int column);
  support::SourceLocation location(int line, int column) const { return {file_, line, column}; }

 private:
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  void advance();
  std::string_view text_;
  std::string_view file_;
  support::Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace cohort::cdl
