#include "cohort/mlab/plan.hpp"

#include "cmdl/keywords.hpp"

namespace cohort::mlab {

std::optional<std::size_t> Plan::find_unit(std::string_view name) const {
  for (std::size_t i = 0; i < units.size(); ++i)
    if (support::same_text_ignoring_case(units[i].name, name)) return i;
  return std::nullopt;
}

}  // namespace cohort::mlab
