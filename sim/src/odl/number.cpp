#include "number.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace cohort::sim::odl {

std::string format_number(double value) {
  if (value == 0.0) value = 0.0;  // No "-0".
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) return "?";
  return std::string(buffer.data(), end);
}

}  // namespace cohort::sim::odl
