#pragma once
/// The Hummer's PC104 stack as the classes see it: the bus, the Brake, the Throttle,
/// the Counter, the Speed and the Steer on it, set up together (brake released, throttle
/// closed, steering straight). What the robot's body and hummerctl drive.

#include "cohort/hw/hummer/brake.hpp"
#include "cohort/hw/hummer/counter.hpp"
#include "cohort/hw/hummer/register_bus.hpp"
#include "cohort/hw/hummer/speed.hpp"
#include "cohort/hw/hummer/steer.hpp"
#include "cohort/hw/hummer/throttle.hpp"

#include <memory>
#include <string>

namespace cohort::hw::hummer {

class HummerStack {
 public:
  /// Sets up the classes on `bus` (kept; not null). Null, with the failing class's
  /// error, when a chip does not answer.
  static std::unique_ptr<HummerStack> open(std::unique_ptr<RegisterBus> bus, std::string* error);
  /// The same on a bus the caller keeps (must outlive the stack).
  static std::unique_ptr<HummerStack> open(RegisterBus& bus, std::string* error);
  HummerStack(const HummerStack&) = delete;
  HummerStack& operator=(const HummerStack&) = delete;

  RegisterBus& bus() { return bus_; }
  Brake brake;
  Throttle throttle;
  Counter counter;
  Speed speed;
  Steer steer;

 private:
  HummerStack(RegisterBus& bus, std::unique_ptr<RegisterBus> owned);
  bool initialize(std::string* error);
  std::unique_ptr<RegisterBus> owned_;
  RegisterBus& bus_;
};

}  // namespace cohort::hw::hummer
