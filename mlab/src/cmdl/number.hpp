#pragma once
// Numbers in CMDL: which words are meant as numbers, and reading them.

#include <optional>
#include <string_view>

namespace cohort::mlab::cmdl {

// A word meant as a number: a digit first, or a sign and/or a point before a digit
// ("20", "-10", "+1.5", ".5", "10.000000"; also malformed ones such as "3x").
bool looks_numeric(std::string_view word);

// The whole of `word` read as a finite decimal number (sign, digits, point, exponent);
// none when anything is left over, when it is written otherwise (hex, "inf") or out of range.
std::optional<double> read_number(std::string_view word);

}  // namespace cohort::mlab::cmdl
