#pragma once
/// Numbers from command-line words, as the tools (simserver, mlab, the robot
/// executables) read their options. Set-up code only, never the control loop.

#include <string_view>

namespace cohort::runtime {

/// The whole of `text` as a finite number ("2", "-0.5", "1e3"); false for an empty
/// word, trailing characters, "inf", "nan" or an overflow.
bool parse_finite_number(std::string_view text, double* out);

/// The whole of `text` as a whole number in base 10; false otherwise or on overflow.
bool parse_whole_number(std::string_view text, long long* out);

}  // namespace cohort::runtime
