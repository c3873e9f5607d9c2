#include "cohort/hw/hummer/counter.hpp"

#include "cohort/hw/hummer/stack_map.hpp"

#include <cmath>
#include <numbers>

namespace cohort::hw::hummer {

namespace {
constexpr int kMaxPolls = 2000;
}

Counter::Counter(RegisterBus& bus) : bus_(bus) {}

bool Counter::fail(const std::string& what) {
  error_ = "counter: " + what;
  return false;
}

bool Counter::read_pulses(std::uint32_t* pulses) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) {  // offset 0 first: it latches the count
    std::uint8_t byte = 0;
    if (!bus_.read(static_cast<std::uint16_t>(stack::kCounterPort + stack::kCounterDistance + i), &byte)) {
      return fail("cannot read the bus (" + bus_.name() + ")");
    }
    v |= std::uint32_t{byte} << (8 * i);
  }
  *pulses = v;
  return true;
}

bool Counter::read_volts(int channel, double* volts) {
  const auto control = static_cast<std::uint16_t>(stack::kCounterPort + stack::kCounterAdControl);
  if (!bus_.write(control, static_cast<std::uint8_t>(channel & 7))) {
    return fail("cannot write the bus (" + bus_.name() + ")");
  }
  switch (wait_for_bits(bus_, control, stack::kAdDone, stack::kAdDone, kMaxPolls)) {
    case WaitResult::ready:
      break;
    case WaitResult::timed_out:
      return fail("the A/D conversion does not finish");
    case WaitResult::bus_failed:
      return fail("cannot read the bus (" + bus_.name() + ")");
  }
  std::uint8_t lo = 0, hi = 0;
  if (!bus_.read(static_cast<std::uint16_t>(stack::kCounterPort + stack::kCounterAdLow), &lo) ||
      !bus_.read(static_cast<std::uint16_t>(stack::kCounterPort + stack::kCounterAdHigh), &hi)) {
    return fail("cannot read the bus (" + bus_.name() + ")");
  }
  const int counts = ((hi & 0x0F) << 8) | lo;
  *volts = counts * stack::kAdFullScaleV / stack::kAdFullScaleCounts;
  return true;
}

bool Counter::read_compass_deg(double* compass_deg) {
  double s = 0, c = 0;
  if (!read_volts(stack::kAdCompassSine, &s) || !read_volts(stack::kAdCompassCosine, &c)) return false;
  const double deg = std::atan2(s - stack::kCompassCentreV, c - stack::kCompassCentreV) * 180.0 / std::numbers::pi;
  *compass_deg = deg < 0 ? deg + 360.0 : deg;
  return true;
}

}  // namespace cohort::hw::hummer
