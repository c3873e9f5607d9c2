#include "lexer.hpp"

namespace cohort::odl {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

bool comment_at(std::string_view text, std::size_t i) {
  return i + 1 < text.size() && text[i] == '-' && text[i + 1] == '-';
}

// A bare word runs until a blank, a line end, a quote, a colon or a comment.
bool ends_word(std::string_view text, std::size_t i) {
  const char c = text[i];
  return is_blank(c) || c == '\n' || c == '"' || c == ':' || comment_at(text, i);
}

}  // namespace

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  // Overlays hold a token every four to eight bytes: a few allocations, not dozens.
  tokens.reserve(text.size() / 8 + 1);
  std::size_t i = 0;
  int line = 1;
  std::size_t line_start = 0;
  bool at_line_start = true;
  auto column_of = [&](std::size_t at) { return static_cast<int>(at - line_start) + 1; };

  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++i;
      ++line;
      line_start = i;
      at_line_start = true;
      continue;
    }
    if (is_blank(c)) {
      ++i;
      continue;
    }
    if (comment_at(text, i)) {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    Token t;
    t.line = line;
    t.column = column_of(i);
    t.first_on_line = at_line_start;
    at_line_start = false;
    const std::size_t start = i;
    if (c == '"') {
      t.type = TokenType::quoted;
      std::size_t close = i + 1;
      while (close < text.size() && text[close] != '"' && text[close] != '\n') ++close;
      if (close < text.size() && text[close] == '"') {
        t.text = text.substr(start + 1, close - start - 1);
        i = close + 1;
      } else {
        // The name runs to the end of the line, less a trailing carriage return.
        std::size_t end = close;
        if (end > start + 1 && text[end - 1] == '\r') --end;
        t.text = text.substr(start + 1, end - start - 1);
        t.unterminated = true;
        i = close;
      }
    } else if (c == ':') {
      t.type = TokenType::colon;
      t.text = text.substr(i, 1);
      ++i;
    } else {
      t.type = TokenType::word;
      while (i < text.size() && !ends_word(text, i)) ++i;
      t.text = text.substr(start, i - start);
    }
    t.length = static_cast<int>(i - start);
    tokens.push_back(t);
  }
  Token end;
  end.type = TokenType::end;
  end.line = line;
  end.column = column_of(i);
  end.first_on_line = true;
  tokens.push_back(end);
  return tokens;
}

}  // namespace cohort::odl
