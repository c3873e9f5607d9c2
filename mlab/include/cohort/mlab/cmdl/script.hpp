#pragma once
/// A CMDL script (MissionLab's Command Description Language) as plain data, as written:
/// its declarations in order (MISSION NAME, OVERLAY, SET, NEW-ROBOT, UNIT, overlay
/// statements, ...) and its numbered steps. Names are not resolved here: `make_plan`
/// checks them against each other and the overlay. The language is in docs/cmdl.md.

#include "cohort/mlab/source_place.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/odl/overlay.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cohort::mlab::cmdl {

/// A name or other text operand: a bare word or a quoted string (without its quotes).
struct Word {
  std::string text;
  bool quoted = false;
  SourcePlace where;
};

/// A number as written ("20", "-10", "10.000000") and its value.
struct Number {
  double value = 0.0;
  std::string text;
  SourcePlace where;
};

/// A value after `SET name` or `key =`: a number, or a bare or quoted word.
struct Value {
  Word word;                     ///< As written.
  std::optional<double> number;  ///< When the word is a (bare) number.
};

/// MISSION NAME "...".
struct MissionName {
  Word name;
  SourcePlace where;
};

/// SCENARIO "...".
struct Scenario {
  Word name;
  SourcePlace where;
};

/// OVERLAY file (quoted or not): the overlay, relative to the script's folder.
struct OverlayFile {
  Word path;
  SourcePlace where;
};

/// MISSION-AREA width height: the mission's area, from (0, 0), as an overlay's
/// MISSION-AREA (the script's replaces the overlay's).
struct MissionArea {
  Number width;
  Number height;
  SourcePlace where;
};

/// SET name [value]: `SET SEED 5052`, `set show-trails on`, `SET HIGHLIGHT-REPELLING-OBSTACLES`.
struct Set {
  Word name;                   ///< As written ("robot-length").
  std::optional<Value> value;  ///< None when the line has only the name.
  SourcePlace where;
};

/// CREATE-OBSTACLES.
struct CreateObstacles {
  SourcePlace where;
};

/// One `key = value` of NEW-ROBOT's parameter list.
struct RobotParameter {
  Word key;
  Value value;
};

/// NEW-ROBOT name executable [colour [host]] [( key = value, ... )].
struct NewRobot {
  Word name;
  Word executable;
  std::optional<Word> colour;
  std::optional<Word> host;
  std::vector<RobotParameter> parameters;  ///< In the order written.
  SourcePlace where;
};

/// Control measures written in the script itself (drv's `SP StartPlace* 3.4 1.84`),
/// parsed with ODL's grammar; their line and column are the script's.
struct OverlayStatement {
  std::vector<odl::Measure> measures;
  SourcePlace where;
};

/// A unit: UNIT <name> members, where each member is a robot (a NEW-ROBOT name or
/// ROBOT) or a sub-unit in parentheses, (<name> members).
struct UnitGroup {
  /// One member, in the order written: a robot kind, or `subunit` (an index into
  /// `subunits`) when `subunit >= 0`.
  struct Member {
    Word robot;
    int subunit = -1;
  };
  Word name;  ///< Without its angle brackets.
  std::vector<Member> members;
  std::vector<UnitGroup> subunits;
  SourcePlace where;  ///< The UNIT keyword, or a sub-unit's '('.
};

/// Every declaration before COMMAND LIST:, in the order written.
using Statement = std::variant<MissionName, Scenario, OverlayFile, MissionArea, Set, CreateObstacles, NewRobot, OverlayStatement,
                               UnitGroup>;

/// One command of a step: `UNIT <unit> <verb> [point [dx dy]] [clauses]`, or `QUIT`.
struct Command {
  runtime::MissionCommand verb = runtime::MissionCommand::none;
  Word verb_word;                    ///< As written ("MOVETO", "Quit").
  std::optional<Word> unit;          ///< None for QUIT.
  std::optional<Word> point;         ///< START, MOVETO, SWEEPTO, FOLLOW, OCCUPY.
  std::optional<Number> dx, dy;      ///< START point dx dy.
  std::optional<Word> formation;     ///< FORMATION name.
  std::optional<Word> technique;     ///< TECHNIQUE name.
  std::optional<Number> speed;       ///< SPEED [=] n.
  std::optional<Number> timeout;     ///< UNTIL TIMEOUT n.
  std::optional<Word> phase_line;    ///< PHASE-LINE name.
  /// ON-COMPLETION: the rest of the command, up to the next clause or AND, as written.
  std::optional<Word> on_completion;
  SourcePlace where;                 ///< The command's first word (UNIT or QUIT).
};

/// A numbered step, `2a. command [AND command ...]`.
struct Step {
  std::string label;  ///< Without its dot: "0", "2a", "11".
  std::vector<Command> commands;
  SourcePlace where;  ///< The label.
};

struct Script {
  std::string file;                      ///< As given to the parser.
  std::vector<Statement> statements;     ///< Declarations, in order.
  std::optional<SourcePlace> command_list;  ///< Where COMMAND LIST: stands; none when absent.
  std::vector<Step> steps;               ///< In order.
};

}  // namespace cohort::mlab::cmdl
