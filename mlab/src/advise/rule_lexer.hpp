#pragma once
// The rule language's words (docs/advise.md): names, numbers, strings and operators,
// each with its line and column; `--` starts a comment to the end of the line.

#include "cohort/support/diagnostic.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::mlab::advise {

struct RuleToken {
  enum class Kind { name, number, string, punct, end };
  Kind kind = Kind::end;
  std::string text;     // A name, a number as written, a string without its quotes, an operator.
  double number = 0.0;  // Kind::number.
  int line = 1, column = 1;
};

// The tokens of `text`, ending with one Kind::end. A character that starts no token,
// a string not closed on its line and a malformed number are reported into `diags`
// (at `file`) and skipped; false then.
bool lex_rules(std::string_view text, std::string_view file, std::vector<RuleToken>* out,
               support::Diagnostics& diags);

}  // namespace cohort::mlab::advise
