#pragma once
// Splits ODL text into tokens with their line and column. `--` starts a comment that
// runs to the end of the line; a quoted name ends at its closing quote on the same
// line (an unterminated one is marked, and ends at the line's end; the parser reports
// it when it reaches it, so that diagnostics come in file order).

#include "token.hpp"

#include <string_view>
#include <vector>

namespace cohort::odl {

// Every token of `text`, the last one of type `end`. Views point into `text`.
std::vector<Token> tokenize(std::string_view text);

}  // namespace cohort::odl
