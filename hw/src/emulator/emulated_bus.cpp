#include "cohort/hw/emulator/emulated_bus.hpp"

namespace cohort::hw::emulator {

bool EmulatedBus::map(std::uint16_t base, std::uint16_t size, RegisterDevice* device) {
  const unsigned end = unsigned{base} + size;
  for (const Mapping& m : mappings_) {
    if (base < unsigned{m.base} + m.size && m.base < end) return false;
  }
  mappings_.push_back({base, size, device});
  return true;
}

const EmulatedBus::Mapping* EmulatedBus::find(std::uint16_t port) const {
  for (const Mapping& m : mappings_) {
    if (port >= m.base && port < unsigned{m.base} + m.size) return &m;
  }
  return nullptr;
}

bool EmulatedBus::read(std::uint16_t port, std::uint8_t* value) {
  ++stats_.reads;
  const Mapping* m = find(port);
  if (!m) {
    ++stats_.unmapped;
    *value = 0xFF;
    return true;
  }
  *value = m->device->read_register(static_cast<std::uint16_t>(port - m->base));
  return true;
}

bool EmulatedBus::write(std::uint16_t port, std::uint8_t value) {
  ++stats_.writes;
  const Mapping* m = find(port);
  if (!m) {
    ++stats_.unmapped;
    return true;
  }
  m->device->write_register(static_cast<std::uint16_t>(port - m->base), value);
  return true;
}

}  // namespace cohort::hw::emulator
