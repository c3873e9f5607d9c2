#include "lexer.hpp"

namespace cohort::mlab::cmdl {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

TokenType punctuation(char c) {
  switch (c) {
    case '(': return TokenType::open_paren;
    case ')': return TokenType::close_paren;
    case ',': return TokenType::comma;
    case '=': return TokenType::equals;
    case ':': return TokenType::colon;
    default: return TokenType::end;  // Not punctuation.
  }
}

// Walks the text once, keeping the line and where it starts.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    tokens.reserve(text_.size() / 6 + 1);
    while (skip_space()) tokens.push_back(next());
    Token end = start_token();
    end.first_on_line = true;
    tokens.push_back(end);
    return tokens;
  }

 private:
  bool comment_here() const { return at_ + 1 < text_.size() && text_[at_] == '-' && text_[at_ + 1] == '-'; }

  // A bare word runs until a blank, a line end, a quote, punctuation, a '<' or a comment.
  bool word_ends_here() const {
    const char c = text_[at_];
    return is_blank(c) || c == '\n' || c == '"' || c == '<' || punctuation(c) != TokenType::end || comment_here();
  }

  // Moves past blanks, line ends and comments; false at the end of the text.
  bool skip_space() {
    while (at_ < text_.size()) {
      if (text_[at_] == '\n') {
        ++line_;
        line_start_ = ++at_;
        fresh_line_ = true;
      } else if (is_blank(text_[at_])) {
        ++at_;
      } else if (comment_here()) {
        while (at_ < text_.size() && text_[at_] != '\n') ++at_;
      } else {
        return true;
      }
    }
    return false;
  }

  Token start_token() const {
    Token t;
    t.line = line_;
    t.column = static_cast<int>(at_ - line_start_) + 1;
    t.offset = at_;
    t.first_on_line = fresh_line_;
    return t;
  }

  Token next() {
    Token t = start_token();
    fresh_line_ = false;
    const char c = text_[at_];
    if (c == '"') {
      quoted(&t);
    } else if (c == '<') {
      angle(&t);
    } else if (const TokenType p = punctuation(c); p != TokenType::end) {
      t.type = p;
      t.text = text_.substr(at_++, 1);
    } else {
      t.type = TokenType::word;
      while (at_ < text_.size() && !word_ends_here()) ++at_;
      t.text = text_.substr(t.offset, at_ - t.offset);
    }
    t.length = static_cast<int>(at_ - t.offset);
    return t;
  }

  // "..." on one line; without its closing quote it runs to the line's end (less a
  // carriage return) and is marked unterminated.
  void quoted(Token* t) {
    t->type = TokenType::quoted;
    const std::size_t first = ++at_;
    while (at_ < text_.size() && text_[at_] != '"' && text_[at_] != '\n') ++at_;
    if (at_ < text_.size() && text_[at_] == '"') {
      t->text = text_.substr(first, at_++ - first);
      return;
    }
    std::size_t last = at_;
    if (last > first && text_[last - 1] == '\r') --last;
    t->text = text_.substr(first, last - first);
    t->unterminated = true;
  }

  // <name>; without its '>' it ends where a word would, and is marked unterminated.
  void angle(Token* t) {
    t->type = TokenType::angle;
    const std::size_t first = ++at_;
    while (at_ < text_.size() && text_[at_] != '>' && !word_ends_here()) ++at_;
    t->text = text_.substr(first, at_ - first);
    if (at_ < text_.size() && text_[at_] == '>') {
      ++at_;
    } else {
      t->unterminated = true;
    }
  }

  std::string_view text_;
  std::size_t at_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
  bool fresh_line_ = true;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text) { return Scanner(text).run(); }

}  // namespace cohort::mlab::cmdl
