#pragma once
/// Numbers written as text, the ways Cohort's messages, dumps and generated code write
/// them. Each is one convention used in several places; a language's own spellings
/// (a C++ double literal, a unit after the number) stay with the language.

#include <string>

namespace cohort::support {

/// The shortest text that reads back as exactly `value` ("50", "0.85", "-200", "1e-07",
/// "1e+300"); -0 is written "0", as a user would write it. How overlays, plans and
/// compiler messages show the numbers they were given.
std::string shortest_number(double value);

/// `value` to six significant digits, printf's %g ("0.3", "12345.7", "1e+06", "inf"):
/// numbers in validation messages and dumps, where a round figure reads best.
std::string rounded_number(double value);

/// `value` to seventeen significant digits, printf's %.17g ("0.29999999999999999",
/// "5"): enough to read back exactly, for text another program reads (CNL that cdlc
/// writes, C++ that cnlc writes, a robot's --param).
std::string exact_number(double value);

}  // namespace cohort::support
