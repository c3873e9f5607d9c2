#pragma once
/// The one loop every mlab run goes through, whatever carries the mission out: the
/// embedded simulator (robots in process or as processes) or robots out there. Each
/// turn it takes what the console sees of the team, lets the mission executor answer
/// with mission steps and progress events, sends the steps, prints and passes on the
/// events, and lets a tick pass. What differs between runs is a TeamLink. The
/// operator's actions (OperatorInput) are taken each turn after the executor's
/// update, so they act on the step it started; a continue moves the mission on at
/// once (a second update on the same view). A RunObserver watches each turn, and a
/// RunPacer may hold the next tick back (the wall clock's pace, a pause): then the
/// loop turns without a tick, taking the operator's actions and keeping the link
/// alive, until the pacer lets it go.

#include "cohort/mlab/operator/check_operator.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/mlab/run/operator_input.hpp"
#include "cohort/mlab/run/progress.hpp"
#include "cohort/mlab/run/run_observer.hpp"
#include "cohort/mlab/run/run_pacer.hpp"
#include "cohort/mlab/run/team_view.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace cohort::mlab {

/// How the loop reaches the team.
class TeamLink {
 public:
  virtual ~TeamLink() = default;
  /// What the console sees now, mission time included; false while there is nothing
  /// to see yet (no robot has reported).
  virtual bool view(TeamView* out) = 0;
  /// Sends one robot (a plan id) its mission step.
  virtual void send(const RobotOrder& order) = 0;
  /// Passes one progress event on (the log, the console's listeners) as `line`.
  virtual void progress(const ProgressEvent& event, const std::string& line) = 0;
  /// Lets one tick pass: a simulator tick, or a wait for the robots' reports. False
  /// when the run must end now (QUIT from outside).
  virtual bool advance() = 0;
  /// Carries out an operator action on the robots (acts_on_team: the joystick, a
  /// personality trait, a parameter), already checked against the mission, from the
  /// next tick on. False, with `why`, when the robots refuse it.
  virtual bool operate(const OperatorAction& action, std::string* why) = 0;
  /// Passes an operator action carried out or refused on (the log, the listeners).
  virtual void operated(const OperatorEvent& event) = 0;
  /// While a tick is held back: handles what has come (heartbeats) without a tick.
  virtual void idle() {}
  /// What the robots report of themselves now, one entry a robot (for observers;
  /// none by default).
  virtual void reports(std::vector<RobotReport>* out) { out->clear(); }
};

struct RunLoopOptions {
  double max_time_s = 7200.0;  ///< Mission time after which the run stops, failed.
  bool quiet = false;          ///< Print only failures (the summary is the caller's).
  /// Where the operator's actions come from, polled in this order each turn; none
  /// for a run without an operator. They must outlive the loop.
  std::vector<OperatorInput*> operators;
  /// What every action is checked against before it is carried out (null: only
  /// scripts checked beforehand give actions).
  const OperatorContext* operator_context = nullptr;
  /// The run's pacing, which takes pause, resume and step (true when it did); unset,
  /// a run has none, and they are refused.
  std::function<bool(const OperatorAction& action, std::string* why)> pacing;
  RunObserver* observer = nullptr;  ///< Watches every turn; null: none.
  RunPacer* pacer = nullptr;        ///< Holds ticks back; null: every tick goes at once.
};

/// Carries `executor`'s plan out over `link` until the mission ends, `stop` is set,
/// the link ends the run, or mission time reaches `max_time_s`. Prints the progress
/// lines on `out` (wall times from `wall_start`). Returns the mission time of the
/// last view.
double run_loop(MissionExecutor& executor, TeamLink& link, const RunLoopOptions& options, const std::atomic<bool>& stop,
                std::chrono::steady_clock::time_point wall_start, std::ostream& out);

}  // namespace cohort::mlab
