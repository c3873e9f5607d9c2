// The one table of mission-command semantics, read by CMDL, the executor, the
// simulator, the robots, the CNL library and CDL.

#include "cohort/mission/mission_command.hpp"
#include "cohort/runtime/formation/shape.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace cohort::mission;

TEST_CASE("the table lists every command once, in the order of the enum") {
  for (std::size_t i = 0; i < kMissionCommands.size(); ++i) {
    const CommandSemantics& row = kMissionCommands[i];
    INFO(row.keyword);
    CHECK(static_cast<std::size_t>(row.command) == i);
    CHECK(&semantics(row.command) == &row);
    // The CDL name is the keyword in lower case.
    std::string lower(row.keyword);
    for (auto& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    CHECK(row.name == lower);
  }
}

TEST_CASE("every default formation is a formation the runtime knows") {
  for (const auto& row : kMissionCommands) {
    INFO(row.keyword);
    if (!row.default_formation.empty()) CHECK(cohort::runtime::parse_formation_shape(row.default_formation));
  }
  CHECK(cohort::runtime::parse_formation_shape(semantics(MissionCommand::sweepto).default_formation) ==
        cohort::runtime::FormationShape::sweep);
}

TEST_CASE("the table's rules agree with each other") {
  for (const auto& row : kMissionCommands) {
    INFO(row.keyword);
    // A command that goes somewhere on its own needs somewhere to go.
    if (row.motion == UnitMotion::travels || row.motion == UnitMotion::occupies)
      CHECK((row.point == PointUse::goal || row.point == PointUse::path));
    // Arrival needs a point to arrive at; only a command with a unit can move one.
    if (row.done == DoneRule::arrival || row.done == DoneRule::arrival_or_timeout) CHECK(row.point != PointUse::none);
    if (row.motion != UnitMotion::still) CHECK(row.takes_unit);
  }
}

TEST_CASE("which commands move the unit: TELOP does, under the operator's joystick") {
  CHECK(moves_unit(MissionCommand::moveto));
  CHECK(moves_unit(MissionCommand::sweepto));
  CHECK(moves_unit(MissionCommand::follow));
  CHECK(moves_unit(MissionCommand::telop));
  CHECK_FALSE(moves_unit(MissionCommand::occupy));
  CHECK_FALSE(moves_unit(MissionCommand::start));
  CHECK_FALSE(moves_unit(MissionCommand::stop));
  CHECK_FALSE(moves_unit(MissionCommand::quit));
  CHECK_FALSE(moves_unit(MissionCommand::none));
  CHECK(occupies(MissionCommand::occupy));
  CHECK(operator_drives(MissionCommand::telop));
  CHECK_FALSE(travels(MissionCommand::telop));
  CHECK(takes_point(MissionCommand::start));
  CHECK_FALSE(takes_point(MissionCommand::telop));
  CHECK_FALSE(takes_point(MissionCommand::stop));
}

TEST_CASE("keywords are found in any case, CDL names exactly, and NONE is no keyword") {
  CHECK(command_by_keyword("MoveTo") == MissionCommand::moveto);
  CHECK(command_by_keyword("quit") == MissionCommand::quit);
  CHECK_FALSE(command_by_keyword("NONE"));
  CHECK_FALSE(command_by_keyword("MOVE"));
  CHECK(command_by_name("none") == MissionCommand::none);
  CHECK(command_by_name("sweepto") == MissionCommand::sweepto);
  CHECK_FALSE(command_by_name("SWEEPTO"));
  CHECK(to_string(MissionCommand::occupy) == "OCCUPY");
}

TEST_CASE("the lists for messages come from the table") {
  CHECK(keyword_list(true) == "START, MOVETO, SWEEPTO, FOLLOW, OCCUPY, TELOP or STOP");
  CHECK(keyword_list(std::nullopt) == "START, MOVETO, SWEEPTO, FOLLOW, OCCUPY, TELOP, STOP or QUIT");
  CHECK(keyword_list(false) == "QUIT");
  CHECK(name_list() == "start, moveto, sweepto, follow, occupy, telop, stop, quit");
}
