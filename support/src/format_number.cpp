#include "cohort/support/format_number.hpp"

#include <array>
#include <charconv>
#include <cstdio>

namespace cohort::support {

std::string shortest_number(double value) {
  if (value == 0.0) value = 0.0;  // No "-0".
  // 32 characters hold any double's shortest form ("-2.2250738585072014e-308").
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string rounded_number(double value) {
  std::array<char, 40> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%g", value);
  return buffer.data();
}

std::string exact_number(double value) {
  std::array<char, 40> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.17g", value);
  return buffer.data();
}

}  // namespace cohort::support
