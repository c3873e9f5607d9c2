#pragma once
/// The register bus in the emulator: boards (RegisterDevice) mapped at their I/O ports,
/// read and written directly in the caller's process. An unmapped port reads 0xFF and
/// ignores writes, as an empty ISA slot does.

#include "cohort/hw/hummer/register_bus.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::hw::emulator {

/// A board on the bus: `offset` is the port less the board's base.
class RegisterDevice {
 public:
  virtual ~RegisterDevice() = default;
  virtual std::uint8_t read_register(std::uint16_t offset) = 0;
  virtual void write_register(std::uint16_t offset, std::uint8_t value) = 0;
};

struct BusStats {
  std::uint64_t reads = 0;
  std::uint64_t writes = 0;
  std::uint64_t unmapped = 0;  ///< Accesses to a port no board answers.
};

class EmulatedBus final : public hummer::RegisterBus {
 public:
  EmulatedBus() = default;
  /// Maps `device` (must outlive the bus) at ports base .. base + size - 1. False when
  /// they overlap a board's already mapped.
  bool map(std::uint16_t base, std::uint16_t size, RegisterDevice* device);

  bool read(std::uint16_t port, std::uint8_t* value) override;
  bool write(std::uint16_t port, std::uint8_t value) override;
  const std::string& name() const override { return name_; }
  const BusStats& stats() const { return stats_; }

 private:
  struct Mapping {
    std::uint16_t base = 0;
    std::uint16_t size = 0;
    RegisterDevice* device = nullptr;
  };
  const Mapping* find(std::uint16_t port) const;
  std::vector<Mapping> mappings_;
  BusStats stats_;
  std::string name_ = "emulator";
};

}  // namespace cohort::hw::emulator
