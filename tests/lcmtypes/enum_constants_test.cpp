// The enum constants of the .lcm files carry the runtime's C++ enums by value,
// so a message field converts with a plain cast in either direction.

#include "cohort/lcmt_command.hpp"
#include "cohort/lcmt_mission_step.hpp"
#include "cohort/lcmt_parameter_change.hpp"
#include "cohort/lcmt_sim_control.hpp"
#include "cohort/runtime/command.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace cohort::lcmtypes::test {
namespace {

using runtime::Action;
using runtime::CommandMode;
using runtime::FormationReference;
using runtime::FormationShape;
using runtime::MissionCommand;

template <typename Enum>
std::int8_t wire(Enum value) {
  return static_cast<std::int8_t>(value);
}

TEST_CASE("mission command constants equal runtime::MissionCommand values in order") {
  using M = lcmt_mission_step;
  const std::vector<std::pair<std::int8_t, MissionCommand>> pairs = {
      {M::COMMAND_NONE, MissionCommand::none},       {M::COMMAND_START, MissionCommand::start},
      {M::COMMAND_MOVETO, MissionCommand::moveto},   {M::COMMAND_SWEEPTO, MissionCommand::sweepto},
      {M::COMMAND_FOLLOW, MissionCommand::follow},   {M::COMMAND_OCCUPY, MissionCommand::occupy},
      {M::COMMAND_TELOP, MissionCommand::telop},     {M::COMMAND_STOP, MissionCommand::stop},
      {M::COMMAND_QUIT, MissionCommand::quit}};
  CHECK(pairs.size() == mission::kMissionCommands.size());  // a new command needs its constant
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    INFO("command " << i);
    CHECK(pairs[i].first == wire(pairs[i].second));
    CHECK(pairs[i].first == static_cast<std::int8_t>(i));
  }
}

TEST_CASE("formation constants equal runtime::FormationShape values in order") {
  using M = lcmt_mission_step;
  const std::vector<std::pair<std::int8_t, FormationShape>> pairs = {
      {M::FORMATION_NONE, FormationShape::none},
      {M::FORMATION_LINE, FormationShape::line},
      {M::FORMATION_LINE_LEFT, FormationShape::line_left},
      {M::FORMATION_LINE_RIGHT, FormationShape::line_right},
      {M::FORMATION_COLUMN, FormationShape::column},
      {M::FORMATION_DIAMOND, FormationShape::diamond},
      {M::FORMATION_WEDGE, FormationShape::wedge},
      {M::FORMATION_WEDGE_LEFT, FormationShape::wedge_left},
      {M::FORMATION_WEDGE_RIGHT, FormationShape::wedge_right},
      {M::FORMATION_SWEEP, FormationShape::sweep}};
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    INFO("formation " << i);
    CHECK(pairs[i].first == wire(pairs[i].second));
    CHECK(pairs[i].first == static_cast<std::int8_t>(i));
  }
}

TEST_CASE("formation reference constants equal runtime::FormationReference values in order") {
  using M = lcmt_mission_step;
  CHECK(M::REFERENCE_UNIT_CENTER == wire(FormationReference::unit_center));
  CHECK(M::REFERENCE_LEADER == wire(FormationReference::leader));
  CHECK(M::REFERENCE_NEIGHBOR == wire(FormationReference::neighbor));
  CHECK(M::REFERENCE_UNIT_CENTER == 0);
  CHECK(M::REFERENCE_LEADER == 1);
  CHECK(M::REFERENCE_NEIGHBOR == 2);
}

TEST_CASE("command mode and action constants equal runtime::CommandMode and runtime::Action values") {
  using C = lcmt_command;
  CHECK(C::MODE_VELOCITY == wire(CommandMode::velocity));
  CHECK(C::MODE_STEER_SPEED == wire(CommandMode::steer_speed));
  CHECK(C::ACTION_NONE == wire(Action::none));
  CHECK(C::ACTION_PICK_UP == wire(Action::pick_up));
  CHECK(C::ACTION_DROP == wire(Action::drop));
  CHECK(C::MODE_VELOCITY == 0);
  CHECK(C::MODE_STEER_SPEED == 1);
  CHECK(C::ACTION_NONE == 0);
  CHECK(C::ACTION_PICK_UP == 1);
  CHECK(C::ACTION_DROP == 2);
}

TEST_CASE("simulator operations and parameter forms are numbered from zero in their documented order") {
  using S = lcmt_sim_control;
  CHECK(S::OP_PAUSE == 0);
  CHECK(S::OP_RESUME == 1);
  CHECK(S::OP_STEP == 2);
  CHECK(S::OP_RESET == 3);
  CHECK(S::OP_SET_SPEED_FACTOR == 4);
  CHECK(S::OP_QUIT == 5);
  using P = lcmt_parameter_change;
  CHECK(P::KIND_KEY_VALUE == 0);
  CHECK(P::KIND_SLIDER == 1);
  CHECK(static_cast<int>(P::ALL_ROBOTS) == -1);
}

}  // namespace
}  // namespace cohort::lcmtypes::test
