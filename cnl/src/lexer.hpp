#pragma once
// The CNL lexer: tokens with their line and column, `--` comments, and the C++
// sections (init ... iend, header/start/check/body ... pend) read as raw text up to
// the line that holds only the next section's keyword.

#include "cohort/cnl/ast.hpp"
#include "cohort/support/diagnostic.hpp"
#include "token.hpp"

#include <initializer_list>
#include <string_view>

namespace cohort::cnl {

class Lexer {
 public:
  /// `file` is the display name (for diagnostics), `file_index` its index in Program::files.
  Lexer(std::string_view text, std::string_view file, int file_index, support::Diagnostics& diagnostics);

  /// The next token; TokenKind::end at the end (and ever after).
  Token next();

  /// Reads C++ text from the line after the current one up to (not including) the
  /// first line holding only one of `ends` (a `--` comment may follow). Sets
  /// `*found` to that keyword, empty at the end of the file. The rest of the
  /// current line must be blank (an error otherwise). Positions the lexer after the
  /// keyword.
  CppText section(std::initializer_list<std::string_view> ends, std::string* found, Where* found_where);

  /// The rest of the current line (up to a `--` comment), for the names after
  /// `check`; `*column` is where it starts. Leaves the lexer at the line's end.
  std::string rest_of_line(int* line, int* column);

  support::SourceLocation location(int line, int column) const { return {file_, line, column}; }
  Where where(int line, int column) const { return {file_index_, line, column}; }

 private:
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  void advance();
  void skip_blanks_and_comments();
  Token lex_number(int line, int column);
  Token lex_string(int line, int column);
  Token lex_constant(int line, int column);
  void skip_cpp_literal(char quote);

  std::string_view text_;
  std::string_view file_;
  int file_index_;
  support::Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace cohort::cnl
