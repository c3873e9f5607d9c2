#include "number.hpp"

#include "lexer.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace cohort::mlab::cmdl {

bool looks_numeric(std::string_view word) { return starts_number(word, 0); }

std::optional<double> read_number(std::string_view word) {
  // from_chars takes a leading '-' but not '+', and reads hex and "inf" forms as well.
  const bool plus = !word.empty() && word.front() == '+';
  if (plus) word.remove_prefix(1);
  if (word.empty() || word.find_first_not_of("0123456789.eE+-") != std::string_view::npos) return std::nullopt;
  if (word.front() == '+' || (plus && word.front() == '-')) return std::nullopt;
  double value = 0.0;
  const char* last = word.data() + word.size();
  const auto [end, ec] = std::from_chars(word.data(), last, value, std::chars_format::general);
  if (ec != std::errc() || end != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace cohort::mlab::cmdl
