#pragma once
/// The one loop every mlab run goes through, whatever carries the mission out: the
/// embedded simulator (robots in process or as processes) or robots out there. Each
/// turn it takes what the console sees of the team, lets the mission executor answer
/// with mission steps and progress events, sends the steps, prints and passes on the
/// events, and lets a tick pass. What differs between runs is a TeamLink. A
/// RunObserver watches each turn, and a RunPacer may hold the next tick back (the
/// wall clock's pace, a pause): then the loop turns without a tick, keeping the link
/// alive, until the pacer lets it go.

#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/progress.hpp"
#include "cohort/mlab/run/run_observer.hpp"
#include "cohort/mlab/run/run_pacer.hpp"
#include "cohort/mlab/run/team_view.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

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
  /// While a tick is held back: handles what has come (heartbeats) without a tick.
  virtual void idle() {}
  /// What the robots report of themselves now, one entry a robot (for observers;
  /// none by default).
  virtual void reports(std::vector<RobotReport>* out) { out->clear(); }
};

struct RunLoopOptions {
  double max_time_s = 7200.0;      ///< Mission time after which the run stops, failed.
  bool quiet = false;              ///< Print only failures (the summary is the caller's).
  RunObserver* observer = nullptr; ///< Watches every turn; null: none.
  RunPacer* pacer = nullptr;       ///< Holds ticks back; null: every tick goes at once.
};

/// Carries `executor`'s plan out over `link` until the mission ends, `stop` is set,
/// the link ends the run, or mission time reaches `max_time_s`. Prints the progress
/// lines on `out` (wall times from `wall_start`). Returns the mission time of the
/// last view.
double run_loop(MissionExecutor& executor, TeamLink& link, const RunLoopOptions& options, const std::atomic<bool>& stop,
                std::chrono::steady_clock::time_point wall_start, std::ostream& out);

}  // namespace cohort::mlab
