#include "cohort/hw/hummer/register_bus.hpp"

namespace cohort::hw::hummer {

WaitResult wait_for_bits(RegisterBus& bus, std::uint16_t port, std::uint8_t mask, std::uint8_t want, int max_polls,
                         std::uint8_t* last) {
  std::uint8_t byte = 0;
  for (int poll = 0; poll < max_polls; ++poll) {
    if (!bus.read(port, &byte)) return WaitResult::bus_failed;
    if (last) *last = byte;
    if ((byte & mask) == want) return WaitResult::ready;
  }
  return WaitResult::timed_out;
}

}  // namespace cohort::hw::hummer
