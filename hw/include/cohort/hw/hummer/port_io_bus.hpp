#pragma once
/// The register bus on a real PC104 stack: port I/O through /dev/port (a byte at file
/// offset P is I/O port P), which needs root (CAP_SYS_RAWIO). Works on any Linux
/// machine with ISA-style ports, without inline assembly.

#include "cohort/hw/hummer/register_bus.hpp"

#include <memory>
#include <string>

namespace cohort::hw::hummer {

class PortIoBus final : public RegisterBus {
 public:
  /// Opens `device` ("/dev/port") for reading and writing. Null, with `error` naming the
  /// device and why (no such device, no permission), when it cannot.
  static std::unique_ptr<PortIoBus> open(const std::string& device, std::string* error);
  ~PortIoBus() override;
  PortIoBus(const PortIoBus&) = delete;
  PortIoBus& operator=(const PortIoBus&) = delete;

  bool read(std::uint16_t port, std::uint8_t* value) override;
  bool write(std::uint16_t port, std::uint8_t value) override;
  const std::string& name() const override { return name_; }

 private:
  PortIoBus(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  int fd_ = -1;
  std::string name_;
};

}  // namespace cohort::hw::hummer
