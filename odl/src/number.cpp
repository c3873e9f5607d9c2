#include "number.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace cohort::odl {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool looks_numeric(std::string_view word) {
  std::size_t i = 0;
  if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
  if (i < word.size() && word[i] == '.') ++i;
  return i < word.size() && is_digit(word[i]);
}

bool parse_number(std::string_view word, double* value) {
  std::string_view digits = word;
  // from_chars takes a leading '-' but not a '+'.
  if (!digits.empty() && digits.front() == '+') {
    digits.remove_prefix(1);
    if (!digits.empty() && digits.front() == '-') return false;
  }
  if (digits.empty()) return false;
  // Only plain decimal: from_chars would also read "inf", "nan" and hex forms, which
  // looks_numeric already keeps out except for a digit-led hex such as "0x1p3".
  for (const char c : digits) {
    if (!(is_digit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  }
  double v = 0.0;
  const char* first = digits.data();
  const char* last = digits.data() + digits.size();
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec != std::errc() || end != last || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

std::string format_number(double value) {
  if (value == 0.0) value = 0.0;  // No "-0".
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) return "?";
  return std::string(buffer.data(), end);
}

}  // namespace cohort::odl
