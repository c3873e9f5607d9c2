#include "cohort/mlab/plan.hpp"

#include "builder.hpp"
#include "cmdl/keywords.hpp"

#include <array>
#include <charconv>

namespace cohort::mlab {

std::optional<std::size_t> Plan::find_unit(std::string_view name) const {
  for (std::size_t i = 0; i < units.size(); ++i)
    if (cmdl::same_text(units[i].name, name)) return i;
  return std::nullopt;
}

std::string plan::format_number(double value) {
  if (value == 0.0) value = 0.0;  // No "-0".
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) return "?";
  return std::string(buffer.data(), end);
}

}  // namespace cohort::mlab
