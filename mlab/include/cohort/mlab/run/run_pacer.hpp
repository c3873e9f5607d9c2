#pragma once
/// The pace of a simulated run: mission time kept to the wall clock times a factor
/// (`--realtime [FACTOR]`), or as fast as it goes (factor 0); and the operator's
/// pause, single step and resume. The run loop asks before each tick how long it
/// must wait. Time is passed in, so tests step it by hand.

#include "cohort/mlab/operator/operator_action.hpp"

#include <chrono>
#include <cstdint>
#include <string>

namespace cohort::mlab {

class RunPacer {
 public:
  using Clock = std::chrono::steady_clock;

  /// `factor`: mission seconds per wall second, >= 0; 0 as fast as it goes.
  explicit RunPacer(double factor = 0.0) : factor_(factor) {}

  double factor() const { return factor_; }
  bool paused() const { return paused_; }

  /// Simulated time stops after the tick under way.
  void pause();
  /// Simulated time goes on, kept to the wall clock from now.
  void resume();
  /// One tick, then paused (from a run going on: paused after its next tick).
  void step();
  /// The operator's `pause`, `resume` or `step` (the run loop's pacing); false, with
  /// `why`, for another action.
  bool apply(const OperatorAction& action, std::string* why);

  /// How long the tick from mission time `time_s` must wait at `now`: zero to go at
  /// once, Clock::duration::max() while paused. A run that falls behind the wall
  /// clock by more than `kMaxLagS` is not made to catch up (no burst of ticks).
  Clock::duration wait_before_tick(double time_s, Clock::time_point now);
  /// The tick went.
  void ticked();

  /// How far behind a paced run may fall before it is kept to the wall clock from where it is.
  static constexpr double kMaxLagS = 0.5;

 private:
  double factor_;
  bool paused_ = false;
  int steps_left_ = 0;       // single steps granted while paused
  bool anchored_ = false;    // (wall_, time_) is where the wall clock and mission time were matched
  Clock::time_point wall_;
  double time_ = 0.0;
};

}  // namespace cohort::mlab
