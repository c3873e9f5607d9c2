#pragma once
// Numbers in ODL: which words are meant as numbers, reading them, and writing them
// back in their shortest exact form.

#include <string>
#include <string_view>

namespace cohort::odl {

// A word meant as a number: a digit first, or a sign and/or a point followed by a
// digit ("50", "-200", "+1.5", ".5", "-.5", "1e3"; also malformed ones such as "3x").
bool looks_numeric(std::string_view word);

// Reads the whole of `word` as a finite decimal number (optional sign, digits, point,
// exponent). False when anything is left over or the value is out of range.
bool parse_number(std::string_view word, double* value);

// The shortest text that reads back as exactly `value` ("50", "0.85", "-200").
std::string format_number(double value);

}  // namespace cohort::odl
