#include "cohort/hw/hummer/hummer_stack.hpp"

#include "cohort/hw/hummer/stack_map.hpp"

namespace cohort::hw::hummer {

HummerStack::HummerStack(RegisterBus& bus, std::unique_ptr<RegisterBus> owned)
    : brake(bus), throttle(bus), counter(bus), speed(brake, throttle, counter), steer(bus, speed),
      owned_(std::move(owned)), bus_(bus) {}

std::unique_ptr<HummerStack> HummerStack::open(std::unique_ptr<RegisterBus> bus, std::string* error) {
  RegisterBus& b = *bus;
  std::unique_ptr<HummerStack> stack(new HummerStack(b, std::move(bus)));
  if (!stack->initialize(error)) return nullptr;
  return stack;
}

std::unique_ptr<HummerStack> HummerStack::open(RegisterBus& bus, std::string* error) {
  std::unique_ptr<HummerStack> stack(new HummerStack(bus, nullptr));
  if (!stack->initialize(error)) return nullptr;
  return stack;
}

bool HummerStack::initialize(std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!brake.initialize()) return fail(brake.error());
  if (!throttle.initialize()) return fail(throttle.error());
  // Where the servo is, is not known: close it over its whole travel, to its stop.
  if (!throttle.pulse(0.0, stack::kThrottleFullTravelS + 0.2, false)) return fail(throttle.error());
  if (!steer.initialize()) return fail(steer.error());
  std::uint32_t pulses = 0;
  if (!counter.read_pulses(&pulses)) return fail(counter.error());
  return true;
}

}  // namespace cohort::hw::hummer
