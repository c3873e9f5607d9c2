#include "rule_lexer.hpp"

#include "cohort/mlab/advise/diagnostic_kinds.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"

namespace cohort::mlab::advise {
namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool lex_rules(std::string_view text, std::string_view file, std::vector<RuleToken>* out,
               support::Diagnostics& diags) {
  out->clear();
  bool ok = true;
  int line = 1;
  std::size_t line_start = 0;
  std::size_t i = 0;
  auto column = [&](std::size_t at) { return static_cast<int>(at - line_start) + 1; };
  auto at = [&](std::size_t k) { return k < text.size() ? text[k] : '\0'; };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '-' && at(i + 1) == '-') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    RuleToken t;
    t.line = line;
    t.column = column(i);
    const std::size_t start = i;
    if (is_letter(c)) {
      // Names: letters, digits, '_', and '-' between letters (unit-center, line-left).
      while (i < text.size() && (is_letter(text[i]) || is_digit(text[i]) ||
                                 (text[i] == '-' && is_letter(at(i + 1)) && i > start)))
        ++i;
      t.kind = RuleToken::Kind::name;
      t.text = std::string(text.substr(start, i - start));
    } else if (is_digit(c) || (c == '.' && is_digit(at(i + 1)))) {
      while (i < text.size() && (is_digit(text[i]) || text[i] == '.')) ++i;
      if (at(i) == 'e' || at(i) == 'E') {
        ++i;
        if (at(i) == '+' || at(i) == '-') ++i;
        while (i < text.size() && is_digit(text[i])) ++i;
      }
      while (i < text.size() && (is_letter(text[i]) || is_digit(text[i]) || text[i] == '.')) ++i;
      t.kind = RuleToken::Kind::number;
      t.text = std::string(text.substr(start, i - start));
      if (!support::parse_finite_number(t.text, &t.number, support::PlusSign::refused)) {
        // Reported, and read on as a number, so that the rule's grammar is still checked.
        diags.report(kinds::bad_number, {file, t.line, t.column},
                     "'" + support::shortened(t.text) + "' is not a number");
        ok = false;
        t.number = 0.0;
      }
    } else if (c == '"') {
      ++i;
      while (i < text.size() && text[i] != '"' && text[i] != '\n') ++i;
      t.kind = RuleToken::Kind::string;
      t.text = std::string(text.substr(start + 1, i - start - 1));
      if (at(i) != '"') {
        // Reported, and read on as a text to the end of the line.
        diags.report(kinds::unterminated_string, {file, t.line, t.column}, "this text has no closing '\"' on its line");
        ok = false;
      } else {
        ++i;
      }
    } else if ((c == '<' || c == '>' || c == '=' || c == '!') && at(i + 1) == '=') {
      t.kind = RuleToken::Kind::punct;
      t.text = std::string(text.substr(i, 2));
      i += 2;
    } else if (c == '<' || c == '>' || c == '+' || c == '-' || c == '*' || c == '/' || c == '(' || c == ')' ||
               c == ',' || c == ':') {
      t.kind = RuleToken::Kind::punct;
      t.text = std::string(1, c);
      ++i;
    } else {
      diags.report(kinds::unexpected_character, {file, t.line, t.column},
                   "unexpected character " + support::shown_byte(c) +
                       (c == '=' ? ": compare with '==', recommend without '='" : ""));
      ok = false;
      ++i;
      continue;
    }
    out->push_back(std::move(t));
  }
  RuleToken end;
  end.line = line;
  end.column = column(i);
  out->push_back(end);
  return ok;
}

}  // namespace cohort::mlab::advise
