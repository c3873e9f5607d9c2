#pragma once
// Splits CMDL text into tokens with their line and column. `--` starts a comment that
// runs to the end of the line. A quoted string ends at its closing quote on the same
// line, an angle name (<scouts>) at its '>'; an unterminated one is marked, and the
// parser reports it when it reaches it, so that diagnostics come in file order.

#include "token.hpp"

#include <string_view>
#include <vector>

namespace cohort::mlab::cmdl {

// Every token of `text`, the last one of type `end`. Views point into `text`.
std::vector<Token> tokenize(std::string_view text);

}  // namespace cohort::mlab::cmdl
