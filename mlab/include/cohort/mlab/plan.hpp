#pragma once
/// A CMDL mission resolved against its overlay: what mlab carries out. The script's
/// robots are numbered, its units are trees of those robots, and every step's
/// commands name their unit and, where they have one, their goal in world
/// coordinates. Plain data: `make_plan` builds it, `describe_plan` prints it, the
/// mission executor runs it.

#include "cohort/mlab/source_place.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/odl/overlay.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::mlab {

using runtime::Vec2;

/// A kind of robot the script declares: NEW-ROBOT, or the built-in `ROBOT`.
struct RobotKind {
  std::string name;        ///< NEW-ROBOT's name ("bluerobot"); "ROBOT" for the built-in one.
  std::string executable;  ///< As written: "mlab-2.0-robot", "robot", "~robot/.../robot"; "ROBOT" for ROBOT.
  std::string colour;      ///< As written ("blue"); "" when none.
  std::string host;        ///< As written; "" means this machine.
  /// Numeric parameters, by key, in the order written (NEW-ROBOT ( key = value, ... )).
  std::vector<std::pair<std::string, double>> parameters;
  /// Parameters with a text value (robot_type = "DRV1", run_type = "SIMULATION"), and
  /// tty_num (a number, but no robot parameter: the original's serial port), as written.
  std::vector<std::pair<std::string, std::string>> settings;
  SourcePlace where;
};

/// One robot of the mission: each member named in a UNIT is one robot.
struct PlanRobot {
  std::int32_t id = 0;    ///< 0, 1, 2, ... in the order the UNIT lines name them.
  std::size_t kind = 0;   ///< Index into Plan::kinds.
  std::string name;       ///< For display: "<unit>-<n>" of its innermost unit, from 1 ("scouts-1-2").
};

/// A unit: a named group of robots and sub-units (UNIT <name> members | (<sub> ...)).
struct Unit {
  std::string name;
  std::optional<std::size_t> parent;     ///< Index into Plan::units; none for a top-level unit.
  std::vector<std::size_t> subunits;     ///< Indices into Plan::units, in the order written.
  std::vector<std::int32_t> members;     ///< Every robot in it and its sub-units, in the order written.
  SourcePlace where;
};

/// One command of a step: UNIT <unit> <command> [point] [clauses].
struct PlanCommand {
  std::optional<std::size_t> unit;       ///< Index into Plan::units; none for QUIT.
  runtime::MissionCommand command = runtime::MissionCommand::none;
  std::string point;                     ///< As written ("PP-CHARLIE"); "" when none.
  /// The goal, world frame: the point for MOVETO, SWEEPTO, OCCUPY and START; for
  /// FOLLOW the route's points in order (the last is the goal).
  std::vector<Vec2> waypoints;
  /// The radius the overlay gives the point (PP Split 500 170 4: 4), for PP, BP, OBJ,
  /// ATK, OBSTACLE, ATTRACTOR, BASKET and OBJECT; 0 when it has none (or a width).
  double point_radius_m = 0.0;
  Vec2 start_spacing = Vec2::Zero();     ///< START point dx dy: the unit's robots this far apart, centred on the point.
  std::optional<runtime::FormationShape> formation;  ///< FORMATION; none: the unit keeps its last one.
  std::string technique;                 ///< TECHNIQUE, as written; "" when none.
  double speed_mps = 0.0;                ///< SPEED; 0 when none.
  double timeout_s = 0.0;                ///< OCCUPY ... UNTIL TIMEOUT n; 0 when none.
  std::string phase_line;                ///< PHASE-LINE name; "" when none.
  std::string on_completion;             ///< ON-COMPLETION, as written; "" when none.
  SourcePlace where;
};

/// A numbered step: its commands run together (AND), and it is done when all are.
struct PlanStep {
  std::string label;                     ///< "0", "2a", "11".
  std::vector<PlanCommand> commands;
  SourcePlace where;
};

/// The world the SET lines and CREATE-OBSTACLES ask for.
struct WorldSettings {
  bool create_obstacles = false;         ///< CREATE-OBSTACLES was given.
  double obstacle_coverage_percent = 0.0;
  double min_obstacle_radius_m = 3.0;    ///< MissionLab's defaults when not SET.
  double max_obstacle_radius_m = 15.0;
  std::uint64_t seed = 1;                ///< SET SEED.
  bool seed_set = false;
  bool show_trails = true;               ///< SET SHOW-TRAILS ON|OFF.
  std::optional<double> cycle_duration_s;  ///< SET CYCLE-DURATION: the control period.
  std::optional<double> robot_length_m;    ///< SET ROBOT-LENGTH: the robots' size.
};

struct Plan {
  std::string script_path;               ///< As given to make_plan.
  std::string mission_name;              ///< MISSION NAME "..."; "" when none.
  std::string scenario;                  ///< SCENARIO "..."; "" when none.
  std::string overlay_path;              ///< Resolved against the script's folder; "" when none.
  /// The overlay, with the script's own overlay statements (drv's SP line) added after
  /// the file's, in script order.
  odl::Overlay overlay;
  /// The overlay's mission area is the script's MISSION-AREA, which replaced the file's.
  bool mission_area_from_script = false;
  WorldSettings world;
  std::vector<RobotKind> kinds;          ///< NEW-ROBOT declarations, then ROBOT if used.
  std::vector<PlanRobot> robots;         ///< By id.
  std::vector<Unit> units;               ///< Each unit before its sub-units (pre-order), as written.
  /// In script order, START steps included. Commands mlab does not carry out (TELOP,
  /// a START for robots already placed) are left out, with a warning; their step stays.
  std::vector<PlanStep> steps;

  /// The unit named `name` (case-insensitive), or none.
  std::optional<std::size_t> find_unit(std::string_view name) const;
};

}  // namespace cohort::mlab
