#include "cohort/support/parse_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace cohort::support {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// `text` without the '+' that `plus` allows; from_chars takes a leading '-' but never a
// '+'. False for a '+' refused, or one followed by a second sign.
bool drop_plus(std::string_view* text, PlusSign plus) {
  if (text->empty() || text->front() != '+') return true;
  if (plus == PlusSign::refused) return false;
  text->remove_prefix(1);
  return text->empty() || (text->front() != '-' && text->front() != '+');
}

template <class Number>
bool whole(std::string_view text, Number* out, PlusSign plus) {
  if (!drop_plus(&text, plus) || text.empty()) return false;
  Number v{};
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, v);
  if (ec != std::errc() || end != last) return false;
  *out = v;
  return true;
}

}  // namespace

bool looks_numeric(std::string_view word) {
  std::size_t i = 0;
  if (i < word.size() && (word[i] == '+' || word[i] == '-')) ++i;
  if (i < word.size() && word[i] == '.') ++i;
  return i < word.size() && is_digit(word[i]);
}

bool parse_finite_number(std::string_view text, double* out, PlusSign plus) {
  if (!drop_plus(&text, plus) || text.empty()) return false;
  // Decimal only: from_chars would also read "inf", "nan" and "infinity".
  if (text.find_first_not_of("0123456789.eE+-") != std::string_view::npos) return false;
  double v = 0.0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, v, std::chars_format::general);
  if (ec != std::errc() || end != last || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parse_whole_number(std::string_view text, long long* out, PlusSign plus) { return whole(text, out, plus); }

bool parse_whole_number(std::string_view text, std::uint64_t* out, PlusSign plus) { return whole(text, out, plus); }

}  // namespace cohort::support
