#pragma once
/// The Counter class (report, section 5.2.2): the counter and A/D board. The distance
/// pickup's pulses (the transmission's output shaft, stack::kDistancePulsesPerM), the
/// A/D's channels in volts (0..10 V), and the compass on two of them.

#include "cohort/hw/hummer/register_bus.hpp"

#include <cstdint>
#include <string>

namespace cohort::hw::hummer {

class Counter {
 public:
  /// The board on `bus` (must outlive it), at stack::kCounterPort.
  explicit Counter(RegisterBus& bus);
  /// The distance counter (it wraps at 2^32). False when the bus fails (error()).
  bool read_pulses(std::uint32_t* pulses);
  /// A/D channel `channel` (0..7) in volts; false when the bus fails or the
  /// conversion does not finish.
  bool read_volts(int channel, double* volts);
  /// The compass heading from its sine and cosine channels: degrees clockwise from
  /// north, 0..360.
  bool read_compass_deg(double* compass_deg);
  const std::string& error() const { return error_; }

 private:
  bool fail(const std::string& what);
  RegisterBus& bus_;
  std::string error_;
};

}  // namespace cohort::hw::hummer
