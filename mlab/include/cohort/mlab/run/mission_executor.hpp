#pragma once
/// Carries out a plan's steps, one control tick at a time, from what the console
/// sees of its robots. Knows nothing of the simulator, LCM or processes: it is fed a
/// TeamView after every tick and answers with the mission steps to send to robots and
/// the progress events. So the same seed gives the same run whether the robots are
/// in process, separate processes or real robots.
///
/// The rules (docs/mlab.md):
/// - A step's commands (AND) start together; the step is done when all are.
/// - MOVETO, SWEEPTO: done when the unit has reached the goal: the centre of its live
///   robots within the arrival radius (a single robot: within its success radius).
///   FOLLOW: the same at each of the route's points in turn.
/// - OCCUPY ... UNTIL TIMEOUT n: done n seconds after the step started; without
///   UNTIL: with an operator (`operator_attached`) done at the operator's continue,
///   headless once the unit has reached the point.
/// - TELOP (in a plan only with an operator): the unit is the joystick's until the
///   operator's continue.
/// - START, STOP: done at once. QUIT ends the mission, completed.
/// - A step not done within `step_timeout_s` fails, and the mission fails there.
/// - A lost robot leaves its units; a unit with no robot left fails its command when
///   `stop_on_loss`, and is done otherwise.

#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/progress.hpp"
#include "cohort/mlab/run/team_view.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace cohort::mlab {

/// What the default robot (the scouts) uses where NEW-ROBOT does not set a key.
struct RobotDefaults {
  double success_radius_m = 5.0;     ///< move_to_goal_success_radius.
  double formation_spacing_m = 50.0; ///< formation_spacing.
  double formation_slop_m = 10.0;    ///< formation_slop.
};

struct ExecutorConfig {
  RobotDefaults defaults;
  double step_timeout_s = 3600.0;  ///< A step not done in this much mission time fails.
  bool stop_on_loss = false;       ///< A unit left without robots fails the mission.
  /// How every step's robots find their stations (mlab run --formation-reference).
  runtime::FormationReference reference = runtime::FormationReference::unit_center;
  /// When set, every step that keeps a formation keeps this one instead (mlab run --formation).
  std::optional<runtime::FormationShape> formation;
  /// The run has an operator: OCCUPY without UNTIL and TELOP wait for continue.
  bool operator_attached = false;
};

/// A mission step to send to one robot.
struct RobotOrder {
  std::int32_t robot_id = -1;
  std::string unit_name;
  runtime::MissionStep step;
};

class MissionExecutor {
 public:
  /// `plan` must outlive the executor.
  MissionExecutor(const Plan& plan, const ExecutorConfig& config);

  /// Where each robot starts (by id), from the units' START commands: the unit's
  /// robots side by side `start_spacing` apart, centred on the point, facing the
  /// unit's first goal away from it (past an OCCUPY of the START area). A robot whose
  /// unit has no START starts at its unit's first goal (`has_start` false then).
  struct StartPose {
    runtime::Pose2 pose;
    bool has_start = false;
  };
  std::vector<StartPose> start_poses() const;

  /// One tick: takes `view` (after the tick), moves on through the steps, and appends
  /// the orders to send before the next tick and what happened. The first call
  /// starts the first step.
  void update(const TeamView& view, std::vector<RobotOrder>* orders, std::vector<ProgressEvent>* events);

  /// The operator's continue: the current step's commands that wait for the operator
  /// are done at the next update. False, with `why`, when none waits (no operator,
  /// or the current step has no such command left).
  bool operator_continue(std::string* why);
  /// True while a command of the current step waits for the operator's continue.
  bool waits_for_operator() const;

  bool finished() const { return finished_; }
  /// Every step ended and none was skipped (a unit of it had lost all its robots).
  bool completed() const { return completed_; }
  /// Steps done so far.
  std::size_t steps_done() const { return steps_done_; }
  /// The step being carried out (index into Plan::steps), or -1.
  std::int32_t current_step() const { return finished_ ? -1 : current_; }

 private:
  struct CommandState {
    bool done = false;
    bool skipped = false;      // ended because its unit had no robot left
    bool continued = false;    // the operator said continue
    std::size_t waypoint = 0;  // FOLLOW: the route point being made for
  };
  bool waits(const PlanCommand& command) const;
  void start_step(const TeamView& view, std::vector<RobotOrder>* orders, std::vector<ProgressEvent>* events);
  void send(const PlanCommand& command, std::size_t waypoint, const TeamView& view, std::vector<RobotOrder>* orders);
  bool reached(const PlanCommand& command, runtime::Vec2 goal, const TeamView& view, int* arrived, int* members) const;
  std::vector<std::int32_t> live_members(std::size_t unit, const TeamView& view) const;
  double kind_parameter(std::size_t unit, const char* key, double fallback) const;
  void finish(bool completed, double time_s, std::vector<ProgressEvent>* events, std::string text);

  const Plan& plan_;
  ExecutorConfig config_;
  std::int32_t current_ = -1;
  double step_started_s_ = 0.0;
  std::vector<CommandState> commands_;
  std::vector<runtime::FormationShape> formation_of_robot_;
  std::vector<bool> lost_reported_;
  // By unit, from its robots' NEW-ROBOT parameters (fixed for the run): what arrival is.
  struct Arrival {
    double radius_m = 0.0, spacing_m = 0.0, slop_m = 0.0;
  };
  std::vector<Arrival> arrival_;
  std::size_t steps_done_ = 0;
  std::size_t steps_skipped_ = 0;
  bool finished_ = false;
  bool completed_ = false;
};

/// "MOVETO PP-DELTA (column)": a command in words, for progress lines; with
/// `waits` (the command waits for the operator) ", until continue" after it.
std::string describe_command(const Plan& plan, const PlanCommand& command, bool waits = false);

}  // namespace cohort::mlab
