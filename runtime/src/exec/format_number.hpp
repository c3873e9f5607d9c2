#pragma once
// Private to the executive: numbers in validation messages, printed the shortest way
// that reads back to the same value, in plain decimals where that stays short
// ("0", "2.5", "100000", "0.000000001", "nan", "inf"; "1e+300" when it would not).

#include <string>

namespace cohort::runtime::exec::detail {

std::string format_number(double value);

}  // namespace cohort::runtime::exec::detail
