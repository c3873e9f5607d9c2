#include "cohort/mlab/run/run_pacer.hpp"

namespace cohort::mlab {

void RunPacer::pause() {
  paused_ = true;
  steps_left_ = 0;
}

void RunPacer::resume() {
  paused_ = false;
  steps_left_ = 0;
  anchored_ = false;  // the wall clock is matched again at the next tick
}

void RunPacer::step() {
  paused_ = true;
  steps_left_ = 1;
  anchored_ = false;
}

bool RunPacer::apply(const OperatorAction& action, std::string* why) {
  switch (action.verb) {
    case OperatorVerb::pause: pause(); return true;
    case OperatorVerb::resume: resume(); return true;
    case OperatorVerb::single_step: step(); return true;
    default:
      if (why) *why = "'" + format_operator_action(action) + "' is no pacing";
      return false;
  }
}

RunPacer::Clock::duration RunPacer::wait_before_tick(double time_s, Clock::time_point now) {
  if (paused_) return steps_left_ > 0 ? Clock::duration::zero() : Clock::duration::max();
  if (factor_ <= 0.0) return Clock::duration::zero();
  if (!anchored_) {
    anchored_ = true;
    wall_ = now;
    time_ = time_s;
  }
  const auto due = wall_ + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>((time_s - time_) / factor_));
  if (now - due > std::chrono::duration<double>(kMaxLagS)) {
    wall_ = now;
    time_ = time_s;
    return Clock::duration::zero();
  }
  return due > now ? due - now : Clock::duration::zero();
}

void RunPacer::ticked() {
  if (paused_ && steps_left_ > 0) --steps_left_;
}

}  // namespace cohort::mlab
