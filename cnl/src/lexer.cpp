#include "lexer.hpp"

#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"

#include <string>

namespace cohort::cnl {

const char* describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::identifier: return "a name";
    case TokenKind::number: return "a number";
    case TokenKind::string: return "a string";
    case TokenKind::constant: return "a constant {...}";
    case TokenKind::semicolon: return "';'";
    case TokenKind::equals: return "'='";
    case TokenKind::comma: return "','";
    case TokenKind::left_bracket: return "'['";
    case TokenKind::right_bracket: return "']'";
    case TokenKind::end: return "the end of the file";
    case TokenKind::invalid: return "an invalid character";
  }
  return "a token";
}

namespace {

bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The line [begin, end) holds only `keyword`, maybe with blanks and a `--` comment.
bool line_is_keyword(std::string_view line, std::string_view keyword) {
  std::size_t i = 0;
  while (i < line.size() && is_blank(line[i])) ++i;
  if (line.substr(i, keyword.size()) != keyword) return false;
  i += keyword.size();
  const std::size_t after = i;
  while (i < line.size() && is_blank(line[i])) ++i;
  if (i == line.size() || line.substr(i, 2) == "--") return true;
  // `check a, b`: names after the keyword (a C++ line such as `check.ok()` is not).
  if (keyword != "check" || i == after) return false;
  for (; i < line.size() && line.substr(i, 2) != "--"; ++i)
    if (!is_name_char(line[i]) && line[i] != ',' && !is_blank(line[i])) return false;
  return true;
}

}  // namespace

Lexer::Lexer(std::string_view text, std::string_view file, int file_index, support::Diagnostics& diagnostics)
    : text_(text), file_(file), file_index_(file_index), diagnostics_(diagnostics) {}

void Lexer::advance() {
  if (pos_ >= text_.size()) return;
  if (text_[pos_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++pos_;
}

void Lexer::skip_blanks_and_comments() {
  for (;;) {
    const char c = peek();
    if (is_blank(c) || c == '\n') {
      advance();
    } else if (c == '-' && peek(1) == '-') {
      while (pos_ < text_.size() && peek() != '\n') advance();
    } else {
      return;
    }
  }
}

Token Lexer::next() {
  skip_blanks_and_comments();
  Token token;
  token.line = line_;
  token.column = column_;
  if (pos_ >= text_.size()) return token;
  const char c = peek();
  if (is_name_start(c)) {
    token.kind = TokenKind::identifier;
    const std::size_t begin = pos_;
    while (is_name_char(peek())) advance();
    token.text = std::string(text_.substr(begin, pos_ - begin));
    return token;
  }
  if (is_digit(c) || ((c == '-' || c == '+' || c == '.') && (is_digit(peek(1)) || (peek(1) == '.' && is_digit(peek(2))))))
    return lex_number(token.line, token.column);
  if (c == '"') return lex_string(token.line, token.column);
  if (c == '{') return lex_constant(token.line, token.column);
  advance();
  switch (c) {
    case ';': token.kind = TokenKind::semicolon; return token;
    case '=': token.kind = TokenKind::equals; return token;
    case ',': token.kind = TokenKind::comma; return token;
    case '[': token.kind = TokenKind::left_bracket; return token;
    case ']': token.kind = TokenKind::right_bracket; return token;
    default: break;
  }
  token.kind = TokenKind::invalid;
  token.text = std::string(1, c);
  diagnostics_.report(kinds::unexpected_character, location(token.line, token.column),
                      "unexpected character " + support::shown_byte(c));
  return token;
}

Token Lexer::lex_number(int line, int column) {
  Token token;
  token.kind = TokenKind::number;
  token.line = line;
  token.column = column;
  const std::size_t begin = pos_;
  if (peek() == '-' || peek() == '+') advance();
  while (is_digit(peek()) || peek() == '.') advance();
  if ((peek() == 'e' || peek() == 'E') &&
      (is_digit(peek(1)) || ((peek(1) == '-' || peek(1) == '+') && is_digit(peek(2))))) {
    advance();
    if (peek() == '-' || peek() == '+') advance();
    while (is_digit(peek())) advance();
  }
  // A name glued to the number (5m, 1.2.3) is not a number.
  while (is_name_char(peek()) || peek() == '.') advance();
  token.text = std::string(text_.substr(begin, pos_ - begin));
  if (!support::parse_finite_number(token.text, &token.number)) {
    diagnostics_.report(kinds::bad_number, location(line, column), "'" + token.text + "' is not a number");
    token.kind = TokenKind::invalid;
  }
  return token;
}

Token Lexer::lex_string(int line, int column) {
  Token token;
  token.kind = TokenKind::string;
  token.line = line;
  token.column = column;
  advance();  // the opening quote
  for (;;) {
    const char c = peek();
    if (pos_ >= text_.size() || c == '\n') {
      diagnostics_.report(kinds::unterminated_string, location(line, column),
                          "unterminated string: a string ends with '\"' on the line it starts");
      token.kind = TokenKind::invalid;
      return token;
    }
    advance();
    if (c == '"') return token;
    if (c == '\\' && (peek() == '"' || peek() == '\\')) {
      token.text.push_back(peek());
      advance();
      continue;
    }
    token.text.push_back(c);
  }
}

void Lexer::skip_cpp_literal(char quote) {
  advance();  // the opening quote
  while (pos_ < text_.size() && peek() != '\n') {
    const char c = peek();
    advance();
    if (c == '\\') {
      advance();
    } else if (c == quote) {
      return;
    }
  }
}

Token Lexer::lex_constant(int line, int column) {
  Token token;
  token.kind = TokenKind::constant;
  token.line = line;
  token.column = column;
  advance();  // '{'
  const std::size_t begin = pos_;
  int depth = 1;
  while (pos_ < text_.size()) {
    const char c = peek();
    if (c == '"' || c == '\'') {
      skip_cpp_literal(c);
      continue;
    }
    if (c == '{') ++depth;
    if (c == '}' && --depth == 0) {
      token.text = std::string(text_.substr(begin, pos_ - begin));
      advance();
      const auto first = token.text.find_first_not_of(" \t\r\n");
      if (first == std::string::npos) {
        diagnostics_.report(kinds::empty_constant, location(line, column),
                            "empty constant '{}': write the C++ value between the braces");
        token.kind = TokenKind::invalid;
      }
      return token;
    }
    advance();
  }
  diagnostics_.report(kinds::unterminated_constant, location(line, column),
                      "unterminated constant: no '}' matches this '{'");
  token.kind = TokenKind::invalid;
  return token;
}

std::string Lexer::rest_of_line(int* line, int* column) {
  *line = line_;
  *column = column_;
  std::string rest;
  while (pos_ < text_.size() && peek() != '\n' && !(peek() == '-' && peek(1) == '-')) {
    rest.push_back(peek());
    advance();
  }
  return rest;
}

CppText Lexer::section(std::initializer_list<std::string_view> ends, std::string* found, Where* found_where) {
  // The rest of the keyword's line must be blank.
  while (is_blank(peek())) advance();
  if (peek() == '-' && peek(1) == '-')
    while (pos_ < text_.size() && peek() != '\n') advance();
  if (pos_ < text_.size() && peek() != '\n') {
    diagnostics_.report(kinds::section_not_alone, location(line_, column_),
                        "a section keyword stands alone on its line: the C++ text starts on the next line");
    while (pos_ < text_.size() && peek() != '\n') advance();
  }
  advance();  // the newline
  CppText cpp;
  cpp.present = true;
  cpp.where = where(line_, 1);
  const std::size_t begin = pos_;
  found->clear();
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    const std::string_view line = text_.substr(pos_, end - pos_);
    for (const std::string_view keyword : ends) {
      if (line_is_keyword(line, keyword)) {
        cpp.text = text_.substr(begin, pos_ - begin);
        *found = std::string(keyword);
        const std::size_t offset = line.find(keyword);
        while (pos_ < text_.size() && pos_ < end - line.size() + offset + keyword.size()) advance();
        *found_where = where(line_, column_ - static_cast<int>(keyword.size()));
        return cpp;
      }
    }
    while (pos_ < end) advance();
    advance();
  }
  cpp.text = text_.substr(begin);
  *found_where = where(line_, column_);
  return cpp;
}

}  // namespace cohort::cnl
