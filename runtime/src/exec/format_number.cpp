#include "format_number.hpp"

#include "cohort/support/format_number.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace cohort::runtime::exec::detail {
namespace {
// Longer plain-decimal renderings than this fall back to the shortest form.
constexpr std::ptrdiff_t kMaxFixedLength = 24;
}  // namespace

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  char* const first = buffer.data();
  char* const last = buffer.data() + buffer.size();
  const auto fixed = std::to_chars(first, last, value, std::chars_format::fixed);
  if (fixed.ec == std::errc() && fixed.ptr - first <= kMaxFixedLength)
    return std::string(first, fixed.ptr);
  return support::shortest_number(value);
}

}  // namespace cohort::runtime::exec::detail
