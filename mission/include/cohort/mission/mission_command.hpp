#pragma once
/// CMDL's mission commands and what each one means, in one table that every part
/// reads: the CMDL parser (keyword, unit, point), the plan (default formation, which
/// clauses apply), the mission executor (the done-rule), the simulator and the robots
/// (whether the unit moves), the CNL library and CDL (the C++ name). Adding a command
/// is a row here and a constant in lcmtypes/lcmt_mission_step.lcm; the compiler's
/// -Wswitch then names every switch over a rule that the new row needs.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cohort::mission {

/// The commands, in the order of the table (and of lcmt_mission_step's COMMAND_*).
enum class MissionCommand : std::uint8_t { none, start, moveto, sweepto, follow, occupy, telop, stop, quit };

/// What a command does with the unit while it runs.
enum class UnitMotion : std::uint8_t {
  still,     ///< Holds still (no step, START, STOP, QUIT).
  travels,   ///< Goes to its point or along its path.
  occupies,  ///< Goes to its point and holds it there.
  driven,    ///< The operator drives it with the joystick (TELOP).
};

/// What the command's point is for.
enum class PointUse : std::uint8_t {
  none,   ///< Takes no point.
  place,  ///< Where the unit is placed (START point [dx dy]).
  goal,   ///< The one point to reach.
  path,   ///< Every vertex of the point, in turn (FOLLOW a path).
};

/// When a command of a step is done.
enum class DoneRule : std::uint8_t {
  at_once,             ///< As soon as it is sent.
  arrival,             ///< When the unit's live members reach the last waypoint.
  arrival_or_timeout,  ///< Arrival; with UNTIL TIMEOUT, when the timeout has passed.
  operator_continue,   ///< When the operator says "continue".
  end_of_mission,      ///< Never on its own: it ends the mission.
};

/// One row of the table.
struct CommandSemantics {
  MissionCommand command;
  std::string_view keyword;            ///< CMDL's word, upper case: "MOVETO".
  std::string_view name;               ///< CDL's and C++'s name: "moveto" (MissionCommand::moveto).
  bool takes_unit;                     ///< "UNIT u MOVETO p"; false for QUIT ("9. QUIT").
  PointUse point;                      ///< What its point is, if it takes one.
  UnitMotion motion;                   ///< What the unit does while it runs.
  std::string_view default_formation;  ///< Its formation when none is named (a FormationShape
                                       ///< name); empty: the unit keeps the one it has.
  DoneRule done;                       ///< When it is done.
};

/// The table, indexed by MissionCommand.
inline constexpr std::array<CommandSemantics, 9> kMissionCommands{{
    {MissionCommand::none, "NONE", "none", false, PointUse::none, UnitMotion::still, "", DoneRule::at_once},
    {MissionCommand::start, "START", "start", true, PointUse::place, UnitMotion::still, "", DoneRule::at_once},
    {MissionCommand::moveto, "MOVETO", "moveto", true, PointUse::goal, UnitMotion::travels, "", DoneRule::arrival},
    {MissionCommand::sweepto, "SWEEPTO", "sweepto", true, PointUse::goal, UnitMotion::travels, "sweep",
     DoneRule::arrival},
    {MissionCommand::follow, "FOLLOW", "follow", true, PointUse::path, UnitMotion::travels, "", DoneRule::arrival},
    {MissionCommand::occupy, "OCCUPY", "occupy", true, PointUse::goal, UnitMotion::occupies, "",
     DoneRule::arrival_or_timeout},
    {MissionCommand::telop, "TELOP", "telop", true, PointUse::none, UnitMotion::driven, "",
     DoneRule::operator_continue},
    {MissionCommand::stop, "STOP", "stop", true, PointUse::none, UnitMotion::still, "", DoneRule::at_once},
    {MissionCommand::quit, "QUIT", "quit", false, PointUse::none, UnitMotion::still, "", DoneRule::end_of_mission},
}};

/// The row of `command`.
constexpr const CommandSemantics& semantics(MissionCommand command) {
  return kMissionCommands[static_cast<std::size_t>(command)];
}

/// The command's CMDL keyword ("MOVETO"); "NONE" for none.
constexpr std::string_view to_string(MissionCommand command) { return semantics(command).keyword; }

/// True while the command moves the unit: it travels, or the operator drives it.
constexpr bool moves_unit(MissionCommand command) {
  const UnitMotion m = semantics(command).motion;
  return m == UnitMotion::travels || m == UnitMotion::driven;
}
/// True for a command that goes to its point or along its path on its own.
constexpr bool travels(MissionCommand command) { return semantics(command).motion == UnitMotion::travels; }
/// True for a command that holds its point (OCCUPY).
constexpr bool occupies(MissionCommand command) { return semantics(command).motion == UnitMotion::occupies; }
/// True for a command the operator drives (TELOP).
constexpr bool operator_drives(MissionCommand command) { return semantics(command).motion == UnitMotion::driven; }
/// True for a command that takes a point.
constexpr bool takes_point(MissionCommand command) { return semantics(command).point != PointUse::none; }

/// The command whose CMDL keyword is `word`, in any case ("moveto", "MoveTo"); nullopt
/// for any other word, "NONE" included.
std::optional<MissionCommand> command_by_keyword(std::string_view word);
/// The command whose CDL name is `name` exactly ("moveto", "none"); nullopt otherwise.
std::optional<MissionCommand> command_by_name(std::string_view name);

/// The CMDL keywords of the commands (none excluded) that `with_unit` says take a unit
/// (true), or all of them (nullopt), as a list for a message: "START, MOVETO, ... or STOP".
std::string keyword_list(std::optional<bool> with_unit);
/// The CDL names of the commands, none excluded: "start, moveto, ..., quit".
std::string name_list();

}  // namespace cohort::mission
