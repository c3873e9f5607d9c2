#include "cohort/mission/mission_command.hpp"

#include "cohort/support/text.hpp"

#include <vector>

namespace cohort::mission {
namespace {

static_assert([] {
  for (std::size_t i = 0; i < kMissionCommands.size(); ++i)
    if (static_cast<std::size_t>(kMissionCommands[i].command) != i) return false;
  return true;
}(), "kMissionCommands must list the commands in the order of MissionCommand");

}  // namespace

std::optional<MissionCommand> command_by_keyword(std::string_view word) {
  for (const auto& c : kMissionCommands)
    if (c.command != MissionCommand::none && support::same_text_ignoring_case(c.keyword, word)) return c.command;
  return std::nullopt;
}

std::optional<MissionCommand> command_by_name(std::string_view name) {
  for (const auto& c : kMissionCommands)
    if (c.name == name) return c.command;
  return std::nullopt;
}

std::string keyword_list(std::optional<bool> with_unit) {
  std::vector<std::string_view> words;
  for (const auto& c : kMissionCommands)
    if (c.command != MissionCommand::none && (!with_unit || c.takes_unit == *with_unit)) words.push_back(c.keyword);
  return support::listed(words, "or");
}

std::string name_list() {
  std::vector<std::string_view> names;
  for (const auto& c : kMissionCommands)
    if (c.command != MissionCommand::none) names.push_back(c.name);
  return support::listed(names, "");
}

}  // namespace cohort::mission
