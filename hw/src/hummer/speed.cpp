#include "cohort/hw/hummer/speed.hpp"

#include "cohort/hw/hummer/stack_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cohort::hw::hummer {

namespace {
constexpr double kWindowS = 0.5;          // the speed is the pulses over this long
constexpr double kLongestPulseS = 0.25;   // a cycle's throttle pulse (4 Hz)
constexpr double kFirstCycleS = 0.1;
// Pulses lost: none in two cycles after one at this speed or more (the pulses' own,
// over that cycle: stopping from it within two cycles needs more than any brake gives,
// for cycles of 0.25 s or less), or none for this long with the throttle open.
constexpr double kLostAboveMps = 2.5;
// Cycles shorter than this (a stop right after a cycle) are not judged, nor measured by.
constexpr double kShortestCycleS = 0.05;
constexpr double kOpenWithoutPulsesS = 3.0;
constexpr double kOpenThrottle = 0.15;
// A cycle longer than this is a missed one, not judged (the loop runs at 4 Hz or more),
// and so is one whose pulses say more than the vehicle's top speed (they were held up).
constexpr double kLongestCycleS = 1.0;
constexpr double kFastestMps = 45.0;
}  // namespace

Speed::Speed(Brake& brake, Throttle& throttle, Counter& counter, const SpeedConfig& config)
    : brake_(brake), throttle_(throttle), counter_(counter), config_(config) {}

void Speed::set_mph(double mph) { set_mps_ = std::max(0.0, mph) * stack::kMpsPerMph; }

bool Speed::fail(const std::string& what) {
  error_ = what;
  return false;
}

bool Speed::judge_cycle(std::uint32_t cycle, double dt, double time_s) {
  // A cycle's readings are stamped when the cycle begins: one held up by a stall of
  // the line (the stack's reply late, its pulses too), and the next one straight after
  // it, read the counter moments apart and show no pulse. So the first empty cycle
  // after a fast one is a suspect, and the second in a row is the fault.
  if (cycle == 0 && (cycle_mps_ >= kLostAboveMps || empty_after_mps_ >= kLostAboveMps)) {
    if (empty_after_mps_ < kLostAboveMps) {
      empty_after_mps_ = cycle_mps_;
      empty_for_s_ = dt;
      cycle_mps_ = 0.0;
      return true;
    }
    pulses_lost_ = true;
    char text[128];
    std::snprintf(text, sizeof text, "counter: no distance pulse in %.2f s at %.1f mph (the pulses are lost)",
                  empty_for_s_ + dt, empty_after_mps_ / stack::kMpsPerMph);
    return fail(text);
  }
  empty_after_mps_ = 0.0;
  cycle_mps_ = cycle / stack::kDistancePulsesPerM / dt;
  const bool open = throttle_.estimate(time_s) >= kOpenThrottle && brake_.commanded_fraction() == 0.0;
  if (cycle == 0 && open) {
    if (open_since_s_ < 0) open_since_s_ = time_s;
    if (time_s - open_since_s_ >= kOpenWithoutPulsesS) {
      pulses_lost_ = true;
      return fail("counter: no distance pulse for 3 s with the throttle open (the pulses are lost)");
    }
  } else {
    open_since_s_ = -1.0;
  }
  return true;
}

bool Speed::measure(double time_s) {
  std::uint32_t pulses = 0;
  if (!counter_.read_pulses(&pulses)) return fail(counter_.error());
  if (count_ > 0) {
    const Reading& last = readings_[static_cast<std::size_t>((next_ + readings_.size() - 1) % readings_.size())];
    const std::uint32_t cycle = pulses - last.pulses;
    const double dt = time_s - last.time_s;
    if (dt < kShortestCycleS) return true;  // too soon to tell anything: the last reading stands
    if (dt > kLongestCycleS || cycle / stack::kDistancePulsesPerM / dt > kFastestMps) {
      // A missed cycle (the host stalled), or the pulses of one (the stack stalled and
      // caught up): nothing to judge by, nor to measure. The readings start afresh.
      count_ = next_ = 0;
      cycle_mps_ = empty_after_mps_ = 0.0;
      open_since_s_ = -1.0;
      ++missed_cycles_;
    } else if (!judge_cycle(cycle, dt, time_s)) {
      return false;
    }
  }
  readings_[static_cast<std::size_t>(next_)] = {time_s, pulses};
  next_ = (next_ + 1) % static_cast<int>(readings_.size());
  count_ = std::min(count_ + 1, static_cast<int>(readings_.size()));
  // The newest reading at least the window old, or the oldest there is.
  const Reading* from = nullptr;
  for (int i = 1; i < count_; ++i) {
    const Reading& r = readings_[static_cast<std::size_t>((next_ - 1 - i + 2 * readings_.size()) % readings_.size())];
    from = &r;
    if (time_s - r.time_s >= kWindowS) break;
  }
  if (from && time_s > from->time_s) {
    measured_mps_ = static_cast<double>(pulses - from->pulses) / stack::kDistancePulsesPerM / (time_s - from->time_s);
  }
  return true;
}

bool Speed::stopping_cycle(double time_s) {
  const double dt = last_time_s_ < 0 ? kFirstCycleS : std::clamp(time_s - last_time_s_, 0.0, 1.0);
  last_time_s_ = time_s;
  integral_ = 0.0;
  if (throttle_.estimate(time_s) > 0.0 && !throttle_.pulsing(time_s) && !throttle_.close(time_s)) {
    return fail(throttle_.error());
  }
  const double target = std::min(config_.stop_brake, std::max(brake_target_, brake_.commanded_fraction()) +
                                                         config_.stop_brake_rate_per_s * dt);
  brake_target_ = target;
  if (std::fabs(target - brake_.commanded_fraction()) > 1e-3 && !brake_.set_fraction(target)) {
    return fail(brake_.error());
  }
  return true;
}

bool Speed::stop(double time_s) {
  if (!pulses_lost_ && !measure(time_s) && !pulses_lost_) return false;
  return stopping_cycle(time_s) && !pulses_lost_;
}

bool Speed::update(double time_s) {
  if (pulses_lost_ || !measure(time_s)) {
    if (pulses_lost_) stopping_cycle(time_s);
    return false;
  }
  if (set_mps_ <= 0.0) return stopping_cycle(time_s);
  const double dt = last_time_s_ < 0 ? kFirstCycleS : std::clamp(time_s - last_time_s_, 0.0, 1.0);
  last_time_s_ = time_s;
  const double e = set_mps_ - measured_mps_;
  integral_ = std::clamp(integral_ + e * dt, -0.3 / config_.ki_per_m, 0.7 / config_.ki_per_m);
  const double effort = config_.kp_per_mps * e + config_.ki_per_m * integral_;
  if (effort > 0.0) {
    brake_target_ = 0.0;
    if (brake_.commanded_fraction() > 0.0 && !brake_.release()) return fail(brake_.error());
    if (!throttle_.move_toward(time_s, effort, kLongestPulseS)) return fail(throttle_.error());
    return true;
  }
  if (!throttle_.move_toward(time_s, 0.0, kLongestPulseS)) return fail(throttle_.error());
  const double brake = std::min(-effort * config_.brake_per_effort, config_.max_running_brake);
  brake_target_ = brake;
  if (std::fabs(brake - brake_.commanded_fraction()) > 0.005 && !brake_.set_fraction(brake)) {
    return fail(brake_.error());
  }
  return true;
}

}  // namespace cohort::hw::hummer
