#include "lexer.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"

#include <string>

namespace cohort::cdl {

const char* describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::identifier: return "a name";
    case TokenKind::number: return "a number";
    case TokenKind::string: return "a string";
    case TokenKind::left_paren: return "'('";
    case TokenKind::right_paren: return "')'";
    case TokenKind::left_brace: return "'{'";
    case TokenKind::right_brace: return "'}'";
    case TokenKind::comma: return "','";
    case TokenKind::colon: return "':'";
    case TokenKind::semicolon: return "';'";
    case TokenKind::equals: return "'='";
    case TokenKind::arrow: return "'->'";
    case TokenKind::caret: return "'^'";
    case TokenKind::star: return "'*'";
    case TokenKind::dot: return "'.'";
    case TokenKind::at: return "'@'";
    case TokenKind::constant: return "a constant {...}";
    case TokenKind::end: return "the end of the file";
    case TokenKind::invalid: return "an invalid character";
  }
  return "a token";
}

namespace {

bool is_name_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_name_char(char c) { return is_name_start(c) || is_digit(c); }

}  // namespace

Lexer::Lexer(std::string_view text, std::string_view file, support::Diagnostics& diagnostics)
    : text_(text), file_(file), diagnostics_(diagnostics) {}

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

Token Lexer::next() {
  for (;;) {
    const char c = peek();
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
      advance();
    } else if (c == '-' && peek(1) == '-') {
      while (pos_ < text_.size() && peek() != '\n') advance();
    } else {
      break;
    }
  }
  Token t;
  t.line = line_;
  t.column = column_;
  if (pos_ >= text_.size()) return t;
  const char c = peek();
  if (is_name_start(c)) {
    const std::size_t begin = pos_;
    while (is_name_char(peek())) advance();
    t.kind = TokenKind::identifier;
    t.text = std::string(text_.substr(begin, pos_ - begin));
    return t;
  }
  if (is_digit(c) || (c == '-' && (is_digit(peek(1)) || (peek(1) == '.' && is_digit(peek(2))))) ||
      (c == '.' && is_digit(peek(1)))) {
    const std::size_t begin = pos_;
    if (c == '-') advance();
    while (is_digit(peek()) || peek() == '.') advance();
    if ((peek() == 'e' || peek() == 'E') && (is_digit(peek(1)) || ((peek(1) == '-' || peek(1) == '+') && is_digit(peek(2))))) {
      advance();
      if (peek() == '-' || peek() == '+') advance();
      while (is_digit(peek())) advance();
    }
    while (is_name_char(peek())) advance();  // 5m is not a number
    t.text = std::string(text_.substr(begin, pos_ - begin));
    if (!support::parse_finite_number(t.text, &t.number)) {
      diagnostics_.report(kinds::bad_number, location(t.line, t.column), "'" + t.text + "' is not a number");
      t.kind = TokenKind::invalid;
    } else {
      t.kind = TokenKind::number;
    }
    return t;
  }
  if (c == '"') {
    advance();
    for (;;) {
      const char d = peek();
      if (pos_ >= text_.size() || d == '\n') {
        diagnostics_.report(kinds::unterminated_string, location(t.line, t.column),
                            "unterminated string: a string ends with '\"' on the line it starts");
        t.kind = TokenKind::invalid;
        return t;
      }
      advance();
      if (d == '"') break;
      if (d == '\\' && (peek() == '"' || peek() == '\\')) {
        t.text.push_back(peek());
        advance();
        continue;
      }
      t.text.push_back(d);
    }
    t.kind = TokenKind::string;
    return t;
  }
  if (c == '-' && peek(1) == '>') {
    advance();
    advance();
    t.kind = TokenKind::arrow;
    return t;
  }
  advance();
  switch (c) {
    case '(': t.kind = TokenKind::left_paren; return t;
    case ')': t.kind = TokenKind::right_paren; return t;
    case '{': t.kind = TokenKind::left_brace; return t;
    case '}': t.kind = TokenKind::right_brace; return t;
    case ',': t.kind = TokenKind::comma; return t;
    case ':': t.kind = TokenKind::colon; return t;
    case ';': t.kind = TokenKind::semicolon; return t;
    case '=': t.kind = TokenKind::equals; return t;
    case '^': t.kind = TokenKind::caret; return t;
    case '*': t.kind = TokenKind::star; return t;
    case '.': t.kind = TokenKind::dot; return t;
    case '@': t.kind = TokenKind::at; return t;
    default: break;
  }
  t.kind = TokenKind::invalid;
  t.text = std::string(1, c);
  diagnostics_.report(kinds::unexpected_character, location(t.line, t.column),
                      "unexpected character " + support::shown_byte(c));
  return t;
}

Token Lexer::constant(int line, int column) {
  Token t;
  t.kind = TokenKind::constant;
  t.line = line;
  t.column = column;
  const std::size_t begin = pos_;
  int depth = 1;
  while (pos_ < text_.size()) {
    const char c = peek();
    if (c == '"' || c == '\'') {
      advance();
      while (pos_ < text_.size() && peek() != c && peek() != '\n') {
        if (peek() == '\\') advance();
        advance();
      }
      advance();
      continue;
    }
    if (c == '{') ++depth;
    if (c == '}' && --depth == 0) {
      t.text = std::string(text_.substr(begin, pos_ - begin));
      advance();
      return t;
    }
    advance();
  }
  diagnostics_.report(kinds::unterminated_constant, location(t.line, t.column),
                      "unterminated constant: no '}' matches this '{'");
  t.kind = TokenKind::invalid;
  return t;
}

}  // namespace cohort::cdl
