#include "format_number.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace cohort::runtime::exec::detail {
namespace {
// Longer plain-decimal renderings than this fall back to exponent form.
constexpr std::ptrdiff_t kMaxFixedLength = 24;
}  // namespace

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  char* const first = buffer.data();
  char* const last = buffer.data() + buffer.size();
  const auto fixed = std::to_chars(first, last, value, std::chars_format::fixed);
  if (fixed.ec == std::errc() && fixed.ptr - first <= kMaxFixedLength)
    return std::string(first, fixed.ptr);
  // 32 characters hold any double's shortest form ("-2.2250738585072014e-308").
  const auto shortest = std::to_chars(first, last, value);
  return std::string(first, shortest.ptr);
}

}  // namespace cohort::runtime::exec::detail
